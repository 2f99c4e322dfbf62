// The what-if page of `quasar analyze --html`: the three tables of format_analysis and a
// small line plot for each sweep, as static HTML with inline SVG drawn here (no script, so
// nothing can fail in the browser; nothing is fetched).
#include <algorithm>
#include <sstream>

#include "io/analyze.hpp"
#include "io/dot_text.hpp"

namespace quasar::io {
namespace {

std::string cell(dd::Value v) {
  return v == dd::kInf ? "&infin;" : std::to_string(v);
}

struct Series {
  std::string name, colour;
  std::vector<std::pair<std::int64_t, dd::Value>> points;  ///< (x, y); kInf = no value
};

/// A line plot of integer series over integer x, infinite points drawn as gaps with a mark
/// on the top edge. `mark_x` draws a dashed vertical line (the default budget).
std::string plot(const std::string& x_label, const std::vector<Series>& series,
                 std::optional<std::int64_t> mark_x) {
  const double w = 420, h = 200, left = 48, right = 12, top = 12, bottom = 36;
  std::int64_t x0 = 0, x1 = 0;
  dd::Value y1 = 0;
  bool any = false;
  for (const Series& s : series)
    for (const auto& [x, y] : s.points) {
      x0 = any ? std::min(x0, x) : x;
      x1 = any ? std::max(x1, x) : x;
      any = true;
      if (y != dd::kInf) y1 = std::max(y1, y);
    }
  if (!any) return "";
  if (x1 == x0) x1 = x0 + 1;
  if (y1 == 0) y1 = 1;
  const auto px = [&](std::int64_t x) {
    return left + (w - left - right) * static_cast<double>(x - x0) / static_cast<double>(x1 - x0);
  };
  const auto py = [&](dd::Value y) {
    return top + (h - top - bottom) * (1.0 - static_cast<double>(y) / static_cast<double>(y1));
  };
  std::ostringstream os;
  os << "<svg class=\"plot\" width=\"" << w << "\" height=\"" << h << "\" viewBox=\"0 0 " << w
     << ' ' << h << "\" role=\"img\">";
  os << "<line x1=\"" << left << "\" y1=\"" << h - bottom << "\" x2=\"" << w - right << "\" y2=\""
     << h - bottom << "\" stroke=\"#888\"/><line x1=\"" << left << "\" y1=\"" << top << "\" x2=\""
     << left << "\" y2=\"" << h - bottom << "\" stroke=\"#888\"/>";
  os << "<text x=\"" << left - 6 << "\" y=\"" << py(y1) + 4 << "\" text-anchor=\"end\">" << y1
     << "</text><text x=\"" << left - 6 << "\" y=\"" << py(0) + 4
     << "\" text-anchor=\"end\">0</text>";
  os << "<text x=\"" << px(x0) << "\" y=\"" << h - bottom + 16 << "\" text-anchor=\"middle\">" << x0
     << "</text><text x=\"" << px(x1) << "\" y=\"" << h - bottom + 16
     << "\" text-anchor=\"middle\">" << x1 << "</text><text x=\"" << (left + w - right) / 2
     << "\" y=\"" << h - 4 << "\" text-anchor=\"middle\">" << html_escape(x_label) << "</text>";
  if (mark_x)
    os << "<line x1=\"" << px(*mark_x) << "\" y1=\"" << top << "\" x2=\"" << px(*mark_x)
       << "\" y2=\"" << h - bottom << "\" stroke=\"#999\" stroke-dasharray=\"4 3\"/>";
  for (const Series& s : series) {
    std::string path;
    for (const auto& [x, y] : s.points) {
      if (y == dd::kInf) {
        os << "<text x=\"" << px(x) << "\" y=\"" << top + 2 << "\" fill=\"" << s.colour
           << "\" text-anchor=\"middle\">&infin;</text>";
        path += ' ';  // a gap
        continue;
      }
      std::ostringstream pt;
      pt << px(x) << ',' << py(y);
      path += (path.empty() || path.back() == ' ' ? "M" : " L") + pt.str();
      os << "<circle cx=\"" << px(x) << "\" cy=\"" << py(y) << "\" r=\"2.5\" fill=\"" << s.colour
         << "\"/>";
    }
    os << "<path d=\"" << path << "\" fill=\"none\" stroke=\"" << s.colour
       << "\" stroke-width=\"1.5\"/>";
  }
  os << "</svg><div class=\"legend\">";
  for (const Series& s : series)
    os << "<span style=\"color:" << s.colour << "\">&#9632;</span> " << html_escape(s.name) << " ";
  if (mark_x) os << "<span class=\"mark\">- - -</span> the default budget";
  os << "</div>";
  return os.str();
}

}  // namespace

std::string analysis_html(const Analysis& a, const std::string& title) {
  std::ostringstream os;
  os << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>quasar analyze: "
     << html_escape(title) << "</title><style>"
     << "body{font:14px/1.4 system-ui,sans-serif;margin:16px;color:#222;background:#fafafa}"
     << "h1{font-size:18px}h2{font-size:15px;margin:18px 0 6px}"
     << "table{border-collapse:collapse}td,th{border-bottom:1px solid #ddd;padding:3px 10px;"
     << "text-align:right}th{color:#555;font-weight:normal}td.goal{text-align:left}"
     << "tr.default td{font-weight:bold}.plot{background:#fff;border:1px solid #ccc;"
     << "border-radius:6px;font-size:11px}.legend{color:#555;margin:4px 0 8px}"
     << ".note{color:#555}</style></head><body>\n";
  os << "<h1>What if: " << html_escape(title) << "</h1>\n";
  os << "<p class=\"note\">min budget of the scenario as given: " << cell(a.min_budget) << "</p>\n";
  os << "<h2>By human bound K</h2>\n<table id=\"by-human-bound\"><tr><th>K</th><th>min "
        "budget</th><th>cooperative value</th></tr>\n";
  Series mb{"min budget", "#c0392b", {}}, coop{"cooperative value", "#2471a3", {}};
  for (const auto& p : a.by_human_bound) {
    os << "<tr><td>" << p.human_bound << "</td><td>" << cell(p.min_budget) << "</td><td>"
       << cell(p.coop_value) << "</td></tr>\n";
    mb.points.push_back({p.human_bound, p.min_budget});
    coop.points.push_back({p.human_bound, p.coop_value});
  }
  os << "</table>\n";
  if (a.bound_stable)
    os << "<p class=\"note\">The same for every larger K: the values stopped changing.</p>\n";
  os << plot("human bound K", {mb, coop}, std::nullopt) << "\n";
  os << "<h2>By budget B (regret strategy)</h2>\n";
  if (a.by_budget.empty()) {
    os << "<p class=\"note\">None: no winning strategy, so no budget.</p>\n";
  } else {
    os << "<table id=\"by-budget\"><tr><th>B</th><th>regret</th></tr>\n";
    Series reg{"regret", "#7d3c98", {}};
    for (const auto& p : a.by_budget) {
      const bool is_default = a.default_budget && p.budget == *a.default_budget;
      os << "<tr" << (is_default ? " class=\"default\"" : "") << "><td>" << p.budget << "</td><td>"
         << cell(p.regret) << (is_default ? " (the default budget)" : "") << "</td></tr>\n";
      reg.points.push_back({p.budget, p.regret});
    }
    os << "</table>\n" << plot("budget B", {reg}, a.default_budget) << "\n";
  }
  os << "<h2>By goal (min budget)</h2>\n<table id=\"by-goal\"><tr><th>min budget</th>"
        "<th class=\"goal\">goal</th></tr>\n";
  for (std::size_t i = 0; i < a.by_goal.size(); ++i)
    os << "<tr><td>" << cell(a.by_goal[i].min_budget) << "</td><td class=\"goal\">"
       << (i + 1 == a.by_goal.size() ? "the whole task: " : "") << html_escape(a.by_goal[i].goal)
       << "</td></tr>\n";
  os << "</table>\n</body></html>\n";
  return os.str();
}

}  // namespace quasar::io
