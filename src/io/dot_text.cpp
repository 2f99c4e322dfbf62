// DOT literals and SVG sanitizing (see dot_text.hpp).
#include "io/dot_text.hpp"

#include <algorithm>
#include <cctype>

namespace quasar::io {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == ':' || c == '-' || c == '_' ||
         c == '.';
}

bool dropped_attribute(const std::string& name) {
  const std::string n = lower(name);
  return n == "href" || n.ends_with(":href") || n.starts_with("on");
}

/// One start or end tag without its dropped attributes ("" when the tag itself goes).
std::string clean_tag(const std::string& tag) {
  std::size_t i = 1;
  const bool end_tag = i < tag.size() && tag[i] == '/';
  if (end_tag) ++i;
  const std::size_t name_begin = i;
  while (i < tag.size() && name_char(tag[i])) ++i;
  const std::string name = lower(tag.substr(name_begin, i - name_begin));
  if (name == "a") return "";
  if (end_tag) return "</" + name + ">";
  std::string out = "<" + tag.substr(name_begin, i - name_begin);
  while (i < tag.size()) {
    while (i < tag.size() && std::isspace(static_cast<unsigned char>(tag[i]))) ++i;
    if (i >= tag.size() || tag[i] == '>' || tag[i] == '/') break;
    const std::size_t ab = i;
    while (i < tag.size() && name_char(tag[i])) ++i;
    if (i == ab) {  // not an attribute name: skip the character
      ++i;
      continue;
    }
    const std::string attr = tag.substr(ab, i - ab);
    std::string value;
    while (i < tag.size() && std::isspace(static_cast<unsigned char>(tag[i]))) ++i;
    if (i < tag.size() && tag[i] == '=') {
      ++i;
      while (i < tag.size() && std::isspace(static_cast<unsigned char>(tag[i]))) ++i;
      const std::size_t vb = i;
      if (i < tag.size() && (tag[i] == '"' || tag[i] == '\'')) {
        const char q = tag[i];
        const std::size_t ve = tag.find(q, i + 1);
        i = ve == std::string::npos ? tag.size() : ve + 1;
      } else {
        while (i < tag.size() && !std::isspace(static_cast<unsigned char>(tag[i])) && tag[i] != '>')
          ++i;
      }
      value = tag.substr(vb, i - vb);
    }
    if (dropped_attribute(attr)) continue;
    out += " " + attr;
    if (!value.empty()) out += "=" + value;
  }
  const bool self_closing = tag.size() >= 2 && tag[tag.size() - 2] == '/';
  return out + (self_closing ? "/>" : ">");
}

/// The end of the tag starting at `at` (quotes respected), or npos.
std::size_t tag_end(const std::string& s, std::size_t at) {
  char quote = 0;
  for (std::size_t i = at + 1; i < s.size(); ++i) {
    if (quote) {
      if (s[i] == quote) quote = 0;
    } else if (s[i] == '"' || s[i] == '\'') {
      quote = s[i];
    } else if (s[i] == '>') {
      return i;
    }
  }
  return std::string::npos;
}

}  // namespace

std::string dot_string(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '\n') {
      out += "\\n";
    } else if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) >= 0x20 && c != 0x7f) {
      out += c;
    }
  }
  return out + "\"";
}

std::string sanitize_svg(const std::string& svg) {
  std::string out;
  std::size_t i = 0;
  const std::string low = lower(svg);
  while (i < svg.size()) {
    if (svg[i] != '<') {
      out += svg[i++];
      continue;
    }
    if (low.compare(i, 4, "<!--") == 0) {  // comments are inert: copied
      const std::size_t e = svg.find("-->", i + 4);
      const std::size_t stop = e == std::string::npos ? svg.size() : e + 3;
      out += svg.substr(i, stop - i);
      i = stop;
      continue;
    }
    const std::size_t e = tag_end(svg, i);
    if (e == std::string::npos) break;  // an unterminated tag: dropped with the rest
    bool skipped = false;
    for (const char* element : {"script", "foreignobject", "iframe", "object", "embed", "set",
                                "animate", "animatemotion", "animatetransform", "handler"}) {
      const std::string open = std::string("<") + element;
      if (low.compare(i, open.size(), open) == 0 &&
          (i + open.size() >= svg.size() || !name_char(svg[i + open.size()]))) {
        // The whole element: to its end tag, or just the tag when it closes itself.
        std::size_t stop = e + 1;
        if (svg[e - 1] != '/') {
          const std::size_t close = low.find("</" + std::string(element), e);
          const std::size_t gt = close == std::string::npos ? close : low.find('>', close);
          stop = gt == std::string::npos ? svg.size() : gt + 1;
        }
        i = stop;
        skipped = true;
        break;
      }
    }
    if (skipped) continue;
    const std::string tag = svg.substr(i, e - i + 1);
    out += tag.size() > 1 && (tag[1] == '!' || tag[1] == '?') ? tag : clean_tag(tag);
    i = e + 1;
  }
  // Whatever is left (text, style values): no scheme that runs code.
  for (std::size_t at; (at = lower(out).find("javascript:")) != std::string::npos;)
    out.replace(at, 11, "javascript-");
  return out;
}

std::string html_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace quasar::io
