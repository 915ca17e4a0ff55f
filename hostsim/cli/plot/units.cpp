#include "units.h"

#include <cctype>

namespace stiffis::cli::plot {

namespace {

bool is_ident(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// The comment text of a line: after (*, /*, // or a leading % / #, up to *) or */.
std::string_view comment_of(std::string_view line) {
  std::size_t start = std::string_view::npos;
  for (const char* open : {"(*", "/*", "//"}) {
    const std::size_t at = line.find(open);
    if (at != std::string_view::npos && at < start) start = at + 2;
  }
  const std::string_view t = trim(line);
  if (start == std::string_view::npos && !t.empty() && (t.front() == '%' || t.front() == '#')) {
    start = line.find(t.front()) + 1;
  }
  if (start == std::string_view::npos) return {};
  std::string_view c = line.substr(start);
  for (const char* close : {"*)", "*/"}) {
    const std::size_t at = c.find(close);
    if (at != std::string_view::npos) c = c.substr(0, at);
  }
  return c;
}

std::string_view unit_text(std::string_view after_colon) {
  const std::size_t end = after_colon.find_first_of(";,");
  return trim(after_colon.substr(0, end));
}

bool is_variable(const fuzzy::System& s, std::string_view name) {
  return s.find_input(name) >= 0 || s.find_output(name) >= 0;
}

}  // namespace

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::map<std::string, std::string> units_from_comments(std::string_view text,
                                                       const fuzzy::System& system) {
  std::map<std::string, std::string> units;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    const std::string_view line = text.substr(pos, nl - pos);
    pos = nl + 1;
    const std::string_view comment = comment_of(line);
    const std::string lc = lower(comment);
    const std::size_t u = lc.find("unit");
    if (u == std::string::npos || (u > 0 && is_ident(lc[u - 1]))) continue;
    std::size_t after = u + 4;
    // Form "unit NAME: U" (the variable named in the comment).
    std::size_t k = after;
    while (k < lc.size() && lc[k] == ' ') ++k;
    std::size_t name_end = k;
    while (name_end < lc.size() && is_ident(lc[name_end])) ++name_end;
    if (name_end > k && name_end < lc.size() && lc[name_end] == ':') {
      const std::string name = lc.substr(k, name_end - k);
      if (is_variable(system, name)) {
        units[name] = std::string(unit_text(comment.substr(name_end + 1)));
        continue;
      }
    }
    // Form "unit: U" on the variable's declaration line.
    if (after >= lc.size() || lc[after] != ':') continue;
    const std::string_view decl = trim(line);
    std::size_t e = 0;
    while (e < decl.size() && is_ident(decl[e])) ++e;
    const std::string name = lower(decl.substr(0, e));
    if (e == 0 || !is_variable(system, name)) continue;
    units[name] = std::string(unit_text(comment.substr(after + 1)));
  }
  return units;
}

std::string axis_label(const std::string& name, const std::map<std::string, std::string>& units) {
  const auto it = units.find(lower(name));
  if (it == units.end() || it->second.empty()) return name;
  return name + " (" + it->second + ")";
}

}  // namespace stiffis::cli::plot
