// Text that goes into pages and to Graphviz and back: HTML text, DOT string literals, and
// the SVG Graphviz returns, made safe to inline in a page.
#pragma once

#include <string>

namespace quasar::io {

/// `text` as HTML text or attribute value: < > & " escaped.
std::string html_escape(const std::string& text);

/// A complete DOT string literal (with its quotes) for `text`: '\\' and '"' escaped, a
/// newline becomes Graphviz's centred line break "\\n", other control characters are
/// dropped. Whatever the text, the literal ends where it should (no DOT injection).
std::string dot_string(const std::string& text);

/// The SVG with everything active removed, for inlining in an HTML page: <script>,
/// <foreignObject>, <iframe>, <object>, <embed> and the animation elements (which can set
/// an href), <a> tags (their content stays), href / xlink:href and every
/// on*= event attribute, and any "javascript:" left in the text. Graphviz never needs
/// them for quasar's graphs (quasar's DOT has no URL attributes).
std::string sanitize_svg(const std::string& svg);

}  // namespace quasar::io
