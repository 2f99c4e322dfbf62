// The self-contained HTML pages of `quasar view` (see play_record.hpp): the data is
// embedded as JSON and drawn by inline JS into inline SVG; nothing is fetched.
#include <string>

#include "common/error.hpp"
#include "io/dot_text.hpp"
#include "io/play_record.hpp"

namespace quasar::io {
namespace {

// Embeds JSON in a <script> element: "<" only occurs inside JSON strings, where \u003c is
// the same character, so "</script>" in a name cannot end the element.
std::string embed(const nlohmann::json& j) {
  const std::string s = j.dump();
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

const char* kCss = R"CSS(
body{font:14px/1.4 system-ui,sans-serif;margin:16px;color:#222;background:#fafafa}
h1{font-size:18px;margin:0 0 4px}
.sub{color:#555;margin-bottom:10px}
#main{display:flex;gap:16px;flex-wrap:wrap;align-items:flex-start}
#scene{background:#fff;border:1px solid #ccc;border-radius:6px}
#info{flex:1 1 300px;max-width:440px}
#info table{border-collapse:collapse;width:100%}
#info td{border-bottom:1px solid #e4e4e4;padding:3px 6px;vertical-align:top}
#info td:first-child{color:#555;white-space:nowrap}
#controls{margin:10px 0;display:flex;gap:6px;align-items:center}
#controls button{font-size:14px;min-width:34px}
#slider{width:360px}
#steps{border-collapse:collapse;margin-top:12px;font-size:13px}
#steps td,#steps th{border:1px solid #ddd;padding:2px 6px;text-align:left}
#steps tr.cur{background:#fff3c4}
#steps tr{cursor:pointer}
#errors{color:#b00;white-space:pre-wrap}
.fin-yes{color:#080;font-weight:bold}.fin-no{color:#a60}
#facts td{padding:1px 6px}.add{color:#080}.del{color:#b00}
.mono{font-family:ui-monospace,monospace}
#why{background:#fff0f0;border:1px solid #e0b0b0;border-radius:6px;padding:6px 10px;margin:8px 0}
#steps tr.matters td:nth-child(3){color:#b00;font-weight:bold}
#steps tr.dead{background:#f3d0d0}#steps tr.dead.cur{background:#f0c090}
)CSS";

const char* kPlayJs = R"JS(
(function () {
  'use strict';
  var errs = document.getElementById('errors');
  window.addEventListener('error', function (e) { errs.textContent += 'error: ' + e.message + '\n'; });
  var data = JSON.parse(document.getElementById('play-data').textContent);
  var N = data.steps.length;
  var states = [data.initial].concat(data.steps.map(function (s) { return s.after; }));
  var cur = 0, timer = null;
  var $ = function (id) { return document.getElementById(id); };
  var NS = 'http://www.w3.org/2000/svg';
  function val(v) { return v === null || v === undefined ? '\u221e' : String(v); }
  function el(tag, attrs, parent, text) {
    var e = document.createElementNS(NS, tag);
    for (var k in attrs) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    if (parent) parent.appendChild(e);
    return e;
  }
  $('step-count').textContent = String(N);
  $('total-cost').textContent = String(data.total_cost);
  $('task').textContent = data.task;
  $('slider').max = String(N);
  if (data.regret) {
    var rows = document.querySelectorAll('.regret-row');
    for (var i = 0; i < rows.length; ++i) rows[i].style.display = '';
  }

  // --- the table seen from above (manipulation worlds) ---
  var W = data.world, pos = {}, labels = {};
  var svg = $('scene');
  var manip = W.kind === 'manipulation';
  if (manip) {
    var R = W.locations.filter(function (l) { return l.region === 'robot'; });
    var H = W.locations.filter(function (l) { return l.region === 'human'; });
    W.boxes.forEach(function (b) { labels[b.name] = b.label; });
    el('rect', {x: 10, y: 10, width: 780, height: 420, rx: 14, fill: '#efe6d6', stroke: '#b9a98c'}, svg);
    el('rect', {x: 20, y: 40, width: 130, height: 380, rx: 8, fill: '#e2e2e2'}, svg);
    el('text', {x: 85, y: 58, 'text-anchor': 'middle', 'font-size': 13, fill: '#555'}, svg, 'else');
    el('rect', {x: 165, y: 40, width: 615, height: 170, rx: 8, fill: '#cfe3f7', id: 'robot-region'}, svg);
    el('text', {x: 175, y: 58, 'font-size': 13, fill: '#245'}, svg, 'robot region');
    el('rect', {x: 165, y: 230, width: 615, height: 190, rx: 8, fill: '#f8d9b8', id: 'human-region'}, svg);
    el('text', {x: 175, y: 412, 'font-size': 13, fill: '#743'}, svg, 'human region');
    [[R, 125], [H, 320]].forEach(function (band) {
      var list = band[0], y = band[1], w = 615 / Math.max(1, list.length);
      list.forEach(function (l, i) {
        var x = 165 + w * (i + 0.5);
        pos[l.name] = {x: x, y: y};
        el('rect', {x: x - 30, y: y - 30, width: 60, height: 60, rx: 4, fill: 'none',
                    stroke: '#888', 'stroke-dasharray': '4 3', 'class': 'slot', 'data-loc': l.name}, svg);
        el('text', {x: x, y: y + 46, 'text-anchor': 'middle', 'font-size': 12, fill: '#333'}, svg, l.name);
      });
    });
    pos['else'] = {x: 85, y: 90};
    var defs = el('defs', {}, svg);
    [['arrow-robot', '#1f5fbf'], ['arrow-human', '#d2691e']].forEach(function (m) {
      var mk = el('marker', {id: m[0], viewBox: '0 0 10 10', refX: 9, refY: 5, markerWidth: 7,
                             markerHeight: 7, orient: 'auto-start-reverse'}, defs);
      el('path', {d: 'M0,0 L10,5 L0,10 z', fill: m[1]}, mk);
    });
    var dyn = el('g', {id: 'dynamic'}, svg);
  } else {
    svg.style.display = 'none';
    $('facts-box').style.display = '';
  }
  // Where each box is drawn in state st (boxes at else are stacked in the else column).
  function layout(st) {
    var at = {}, stack = 0;
    W.boxes.forEach(function (b) {
      var l = st.boxes[b.name];
      if (l === 'else') { at[b.name] = {x: 85, y: 140 + 58 * stack++}; }
      else if (l !== 'ee' && pos[l]) { at[b.name] = {x: pos[l].x, y: pos[l].y}; }
    });
    var r = st.robot, g = {x: 85, y: 80};
    if (r.heading_to && at[r.heading_to]) g = at[r.heading_to];
    else if (r.at && pos[r.at] && r.at !== 'else') g = pos[r.at];
    if (r.holding) at[r.holding] = {x: g.x, y: g.y};
    return {boxes: at, gripper: g};
  }
  function arrow(parent, a, b, cls, color) {
    if (!a || !b || (a.x === b.x && a.y === b.y)) return;
    el('line', {x1: a.x, y1: a.y, x2: b.x, y2: b.y, stroke: color, 'stroke-width': 3, opacity: 0.85,
                'stroke-dasharray': cls === 'robot-move' ? '7 4' : '', 'class': cls,
                'marker-end': 'url(#arrow-' + (cls === 'robot-move' ? 'robot' : 'human') + ')'}, parent);
  }
  function drawScene(k) {
    var dyn = $('dynamic');
    while (dyn.firstChild) dyn.removeChild(dyn.firstChild);
    var st = states[k], L = layout(st);
    W.boxes.forEach(function (b) {
      var p = L.boxes[b.name], loc = st.boxes[b.name];
      if (!p) return;
      var g = el('g', {'class': 'box', 'data-box': b.name, 'data-loc': loc}, dyn);
      el('rect', {x: p.x - 22, y: p.y - 22, width: 44, height: 44, rx: 5,
                  fill: loc === 'ee' ? '#fff7a8' : '#fffdf4', stroke: '#5a4a2a', 'stroke-width': 2}, g);
      el('text', {x: p.x, y: p.y + 7, 'text-anchor': 'middle', 'font-size': 22, 'font-weight': 'bold',
                  fill: '#3a2a10'}, g, labels[b.name]);
      el('text', {x: p.x + 19, y: p.y + 19, 'text-anchor': 'end', 'font-size': 9, fill: '#776'}, g, b.name);
    });
    var gp = L.gripper;
    var grip = el('g', {id: 'gripper', 'data-at': st.robot.at || '', 'data-holding': st.robot.holding || ''}, dyn);
    el('line', {x1: 470, y1: 12, x2: gp.x, y2: gp.y - 34, stroke: '#555', 'stroke-width': 4}, grip);
    el('path', {d: 'M' + (gp.x - 30) + ',' + (gp.y + 10) + ' V' + (gp.y - 32) + ' H' + (gp.x + 30) +
                   ' V' + (gp.y + 10), fill: 'none', stroke: '#333', 'stroke-width': 5,
                'stroke-linejoin': 'round'}, grip);
    if (k > 0) {
      var prev = layout(states[k - 1]), step = data.steps[k - 1];
      arrow(dyn, prev.gripper, L.gripper, 'robot-move', '#1f5fbf');
      if (step.human !== 'pass') step.human.moves.forEach(function (m) {
        arrow(dyn, pos[m.from], pos[m.to], 'human-move', '#d2691e');
      });
    }
  }
  function drawFacts(k) {
    var tb = $('facts');
    while (tb.firstChild) tb.removeChild(tb.firstChild);
    var now = states[k].atoms, before = k > 0 ? states[k - 1].atoms : [];
    function row(cls, sign, a) {
      var tr = document.createElement('tr'), td = document.createElement('td');
      td.className = cls + ' mono'; td.textContent = sign + ' ' + a; tr.appendChild(td); tb.appendChild(tr);
    }
    now.forEach(function (a) { if (k === 0 || before.indexOf(a) < 0) row('add', k === 0 ? ' ' : '+', a); });
    before.forEach(function (a) { if (now.indexOf(a) < 0) row('del', '\u2212', a); });
  }
  function show(k) {
    cur = Math.max(0, Math.min(N, k));
    $('slider').value = String(cur);
    $('cur-step').textContent = String(cur);
    var st = states[cur], step = cur > 0 ? data.steps[cur - 1] : null;
    $('robot-act').textContent = step ? step.robot.name + ' (cost ' + step.cost + ')' : '\u2014 (initial state)';
    $('human-act').textContent = step ? (step.human === 'pass' ? 'pass' : step.human.name) : '\u2014';
    $('cost-so-far').textContent = step ? String(step.cost_so_far) : '0';
    $('dfa').textContent = (step ? (cur > 1 ? data.steps[cur - 2].after.dfa : data.initial.dfa) + ' \u2192 ' : '') + st.dfa;
    $('value').textContent = val(st.value);
    $('optimal').textContent = cur < N ? data.steps[cur].optimal.join(', ') : '\u2014';
    if (data.regret) {
      $('u').textContent = val(st.u); $('b').textContent = val(st.b);
      $('regret').textContent = val(st.value);
    }
    var fin = st.accepting;
    $('finished').textContent = fin ? 'yes' : 'no';
    $('finished').className = fin ? 'fin-yes' : 'fin-no';
    var trs = $('steps').querySelectorAll('tbody tr');
    for (var i = 0; i < trs.length; ++i) trs[i].className = (i === cur ? 'cur' : '') + (trs[i].dataset.mark || '');
    if (manip) drawScene(cur); else drawFacts(cur);
  }
  // The list of steps.
  var tbody = $('steps').querySelector('tbody');
  states.forEach(function (st, k) {
    var tr = document.createElement('tr'), s = k > 0 ? data.steps[k - 1] : null;
    [String(k), s ? s.robot.name : 'initial', s ? (s.human === 'pass' ? 'pass' : s.human.name) : '',
     s ? String(s.cost_so_far) : '0', val(st.value)].forEach(function (t) {
      var td = document.createElement('td'); td.textContent = t; tr.appendChild(td);
    });
    var note = '';
    if (s && s.matters) note = 'matters';
    if (st.dead) note += (note ? ', ' : '') + 'task dead';
    var td = document.createElement('td'); td.textContent = note; tr.appendChild(td);
    tr.dataset.mark = (s && s.matters ? ' matters' : '') + (st.dead ? ' dead' : '');
    tr.addEventListener('click', function () { stop(); show(k); });
    tbody.appendChild(tr);
  });
  // A lost game's witness (quasar solve): why the robot loses.
  if (data.explanation) {
    var ex = data.explanation, b = ex.largest_realizable_bound, parts = [];
    parts.push(ex.dead_step === null ? 'the task never dies: the human wins by repeating a loop'
               : 'the task is dead ' + (ex.dead_step === 0 ? 'from the start' : 'after step ' + ex.dead_step));
    parts.push('human moves that matter: ' + (ex.moves_that_matter.length ? 'step ' + ex.moves_that_matter.join(', ') : 'none'));
    parts.push('largest winnable human bound: ' + (b === null ? 'none' : b === 'every' ? 'every finite K' : 'K = ' + b));
    if (ex.blockable_conjuncts) parts.push('blockable conjuncts: ' + (ex.blockable_conjuncts.length ? ex.blockable_conjuncts.join('; ') : 'none'));
    $('why').textContent = 'Lost game: ' + parts.join('; ') + '.';
    $('why').style.display = '';
  }
  function stop() { if (timer) { clearInterval(timer); timer = null; $('play').textContent = '\u25b6'; } }
  function toggle() {
    if (timer) { stop(); return; }
    if (cur >= N) show(0);
    $('play').textContent = '||';
    timer = setInterval(function () { if (cur >= N) stop(); else show(cur + 1); }, 900);
  }
  $('first').onclick = function () { stop(); show(0); };
  $('prev').onclick = function () { stop(); show(cur - 1); };
  $('next').onclick = function () { stop(); show(cur + 1); };
  $('last').onclick = function () { stop(); show(N); };
  $('play').onclick = toggle;
  $('slider').oninput = function () { stop(); show(parseInt($('slider').value, 10)); };
  document.addEventListener('keydown', function (e) {
    if (e.key === 'ArrowRight') { stop(); show(cur + 1); }
    else if (e.key === 'ArrowLeft') { stop(); show(cur - 1); }
    else if (e.key === 'Home') { stop(); show(0); }
    else if (e.key === 'End') { stop(); show(N); }
    else if (e.key === ' ') { e.preventDefault(); toggle(); }
  });
  // #step=N or #step=last opens the page at that step.
  var m = /step=(\d+|last)/.exec(location.hash);
  show(m ? (m[1] === 'last' ? N : parseInt(m[1], 10)) : 0);
})();
)JS";

const char* kStrategyJs = R"JS(
(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('strategy-data').textContent);
  var tb = document.querySelector('#states tbody');
  function val(v) { return v === null || v === undefined ? '\u221e' : String(v); }
  data.states.forEach(function (s) {
    var vars = Object.keys(s.vars).map(function (k) { return k + '=' + s.vars[k]; }).join(' ');
    var succ = s.successors.map(function (e) { return e.human + ' \u2192 ' + e.to; }).join('; ');
    var cells = [String(s.id), vars + (s.k !== undefined ? ' k=' + s.k : ''), String(s.dfa),
                 s.accepting ? 'yes' : '', val(s.value), s.action ? s.action.name + '(' + s.action.args.join(',') + ')' : '',
                 s.optimal.join(', '), succ];
    var tr = document.createElement('tr');
    cells.forEach(function (t) { var td = document.createElement('td'); td.textContent = t; tr.appendChild(td); });
    tr.id = 'state-' + s.id;
    tb.appendChild(tr);
  });
  document.getElementById('count').textContent = String(data.states.length);
  var q = document.getElementById('search');
  q.addEventListener('input', function () {
    var words = q.value.toLowerCase().split(/\s+/).filter(Boolean), shown = 0;
    var rows = tb.querySelectorAll('tr');
    for (var i = 0; i < rows.length; ++i) {
      var t = rows[i].textContent.toLowerCase();
      var ok = words.every(function (w) { return t.indexOf(w) >= 0; });
      rows[i].style.display = ok ? '' : 'none';
      if (ok) ++shown;
    }
    document.getElementById('count').textContent = String(shown);
  });
})();
)JS";

}  // namespace

std::string play_html(const nlohmann::json& play) {
  const std::string title = "quasar play" + (play.value("scenario", std::string()).empty()
                                                 ? std::string()
                                                 : ": " + play["scenario"].get<std::string>());
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>";
  h += html_escape(title);
  h += "</title>\n<style>";
  h += kCss;
  h += "</style></head>\n<body>\n<h1>" + html_escape(title) + "</h1>\n";
  h += "<div class=\"sub\">objective <b>" + html_escape(play.value("objective", std::string())) +
       "</b>, <span id=\"step-count\"></span> steps, total cost <b id=\"total-cost\"></b>";
  if (play.contains("play_regret"))
    h += ", regret of this play <b id=\"play-regret\">" +
         (play["play_regret"].is_null() ? std::string("&infin;")
                                        : std::to_string(play["play_regret"].get<long long>())) +
         "</b>";
  h += " &mdash; " + html_escape(play.value("end", std::string())) + "</div>\n";
  h += "<div id=\"why\" style=\"display:none\"></div>\n";
  h += "<div id=\"controls\"><button id=\"first\" title=\"first (Home)\">|&#x25C0;</button>"
       "<button id=\"prev\" title=\"previous (&larr;)\">&#x25C0;</button>"
       "<button id=\"play\" title=\"play/pause (space)\">&#x25B6;</button>"
       "<button id=\"next\" title=\"next (&rarr;)\">&#x25B6;&#x25B6;</button>"
       "<button id=\"last\" title=\"last (End)\">&#x25B6;|</button>"
       "<input type=\"range\" id=\"slider\" min=\"0\" max=\"0\" value=\"0\"> step "
       "<b id=\"cur-step\">0</b></div>\n";
  h += "<div id=\"main\"><svg id=\"scene\" width=\"800\" height=\"440\" viewBox=\"0 0 800 440\" "
       "role=\"img\" aria-label=\"the table seen from above\"></svg>\n"
       "<div id=\"facts-box\" style=\"display:none\"><b>facts (+ added, &minus; removed by "
       "this step)</b><table id=\"facts\"></table></div>\n<div id=\"info\"><table>"
       "<tr><td>robot</td><td id=\"robot-act\"></td></tr>"
       "<tr><td>human</td><td id=\"human-act\"></td></tr>"
       "<tr><td>cost so far</td><td id=\"cost-so-far\"></td></tr>"
       "<tr><td>DFA state</td><td id=\"dfa\"></td></tr>"
       "<tr><td>value</td><td id=\"value\"></td></tr>"
       "<tr class=\"regret-row\" style=\"display:none\"><td>u (cost so far)</td><td "
       "id=\"u\"></td></tr>"
       "<tr class=\"regret-row\" style=\"display:none\"><td>b (best alternative)</td><td "
       "id=\"b\"></td></tr>"
       "<tr class=\"regret-row\" style=\"display:none\"><td>regret value</td><td "
       "id=\"regret\"></td></tr>"
       "<tr><td>next optimal</td><td id=\"optimal\" class=\"mono\"></td></tr>"
       "<tr><td>task</td><td id=\"task\" class=\"mono\"></td></tr>"
       "<tr><td>finished</td><td id=\"finished\"></td></tr></table></div></div>\n";
  h += "<table id=\"steps\"><thead><tr><th>step</th><th>robot</th><th>human</th><th>cost so "
       "far</th><th>value</th><th>note</th></tr></thead><tbody></tbody></table>\n<pre "
       "id=\"errors\"></pre>\n";
  h += "<script type=\"application/json\" id=\"play-data\">" + embed(play) + "</script>\n";
  h += "<script>";
  h += kPlayJs;
  h += "</script>\n</body></html>\n";
  return h;
}

std::string strategy_json_dot(const nlohmann::json& strategy) {
  // Every text from the file goes through dot_string (a name ending in '\\' must not end
  // the literal); node ids must be state numbers, never text spliced into the DOT.
  auto node = [](const nlohmann::json& id) {
    if (!id.is_number_integer() || id.get<std::int64_t>() < 0)
      throw Error(ErrorKind::input,
                  "strategy file: a state id or successor \"to\" is not a "
                  "state number (got " +
                      id.dump() + ")");
    return "n" + id.dump();
  };
  auto text = [](const nlohmann::json& v) {
    return v.is_string() ? v.get<std::string>() : v.dump();
  };
  std::string d = "digraph strategy {\n  rankdir=LR;\n  node [shape=box, fontsize=10];\n";
  for (const auto& s : strategy["states"]) {
    std::string label;
    if (s.contains("vars") && s["vars"].is_object())
      for (auto it = s["vars"].begin(); it != s["vars"].end(); ++it) label += text(*it) + " ";
    label += "\ndfa " + text(s.value("dfa", nlohmann::json())) + ", value " +
             (s.value("value", nlohmann::json()).is_null() ? std::string("inf") : text(s["value"]));
    if (s.contains("action") && s["action"].is_object()) {
      std::string args;
      if (s["action"].contains("args") && s["action"]["args"].is_array())
        for (const auto& x : s["action"]["args"]) args += (args.empty() ? "" : ",") + text(x);
      label += "\n" + text(s["action"].value("name", nlohmann::json())) + "(" + args + ")";
    }
    d += "  " + node(s["id"]) + " [label=" + dot_string(label) +
         (s.value("accepting", false) ? ", peripheries=2" : "") + "];\n";
    if (s.contains("successors") && s["successors"].is_array())
      for (const auto& e : s["successors"])
        d += "  " + node(s["id"]) + " -> " + node(e.value("to", nlohmann::json())) +
             " [label=" + dot_string(text(e.value("human", nlohmann::json()))) + "];\n";
  }
  return d + "}\n";
}

std::string strategy_html(const nlohmann::json& strategy, const std::string& svg,
                          const std::string& note) {
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
       "<title>quasar strategy</title>\n<style>";
  h += kCss;
  h += "#states{border-collapse:collapse;font-size:13px}#states td,#states th{border:1px solid "
       "#ddd;padding:2px 6px;text-align:left;vertical-align:top}#graph svg{max-width:100%;"
       "height:auto}</style></head>\n<body>\n<h1>quasar strategy</h1>\n";
  h += "<div class=\"sub\">objective <b>" +
       html_escape(strategy.value("objective", std::string())) + "</b>, initial value <b>" +
       (strategy.contains("initial_value") && !strategy["initial_value"].is_null()
            ? strategy["initial_value"].dump()
            : std::string("&infin;")) +
       "</b>, tie-break: " + html_escape(strategy.value("tie_break", std::string("-"))) +
       (strategy.value("truncated", false) ? " (outcome truncated)" : "") + "</div>\n";
  if (!note.empty()) h += "<p>" + html_escape(note) + "</p>\n";
  if (!svg.empty()) h += "<div id=\"graph\">" + sanitize_svg(svg) + "</div>\n";
  h += "<p><input id=\"search\" type=\"search\" placeholder=\"search states (words: on(b0 l3 "
       "transit …)\" size=\"50\"> <span id=\"count\"></span> states</p>\n";
  h += "<table id=\"states\"><thead><tr><th>id</th><th>state</th><th>DFA</th><th>accepting</"
       "th><th>value</th><th>action</th><th>optimal</th><th>human &rarr; next</th></tr></"
       "thead><tbody></tbody></table>\n";
  h += "<script type=\"application/json\" id=\"strategy-data\">" + embed(strategy) +
       "</script>\n<script>";
  h += kStrategyJs;
  h += "</script>\n</body></html>\n";
  return h;
}

}  // namespace quasar::io
