#include "page_files.h"

#include <sys/stat.h>

#include <algorithm>
#include <charconv>
#include <climits>
#include <cstdlib>

namespace stiffis::studio {

namespace {

// %XX decoded; false for a malformed escape.
bool percent_decode(std::string_view in, std::string& out) {
  out.clear();
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (in[i] != '%') {
      out.push_back(in[i]);
      continue;
    }
    unsigned char byte = 0;
    const char* digits = in.data() + i + 1;
    if (i + 2 >= in.size() || std::from_chars(digits, digits + 2, byte, 16).ptr != digits + 2) {
      return false;
    }
    out.push_back(static_cast<char>(byte));
    i += 2;
  }
  return true;
}

bool safe_segments(const std::string& path) {
  if (path.find('\\') != std::string::npos || path.find('\0') != std::string::npos) return false;
  std::size_t start = 1;  // after the leading '/'
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    const std::string_view segment(path.data() + start, end - start);
    if (segment == ".." || segment == ".") return false;
    start = end + 1;
  }
  return true;
}

bool is_inside(const std::string& root, const std::string& resolved) {
  return resolved == root ||
         (resolved.size() > root.size() && resolved.compare(0, root.size(), root) == 0 &&
          (root.back() == '/' || resolved[root.size()] == '/'));
}

}  // namespace

int resolve_page_file(const std::string& root, std::string_view target, std::string& path) {
  const std::string_view without_query = target.substr(0, target.find_first_of("?#"));
  std::string decoded;
  if (without_query.empty() || without_query.front() != '/' ||
      !percent_decode(without_query, decoded) || !safe_segments(decoded)) {
    return 403;
  }
  std::string candidate = root + decoded;
  struct stat info {};
  if (stat(candidate.c_str(), &info) == 0 && S_ISDIR(info.st_mode)) {
    candidate += candidate.back() == '/' ? "index.html" : "/index.html";
  }
  char resolved[PATH_MAX];
  if (realpath(candidate.c_str(), resolved) == nullptr) return 404;
  if (!is_inside(root, resolved)) return 403;
  if (stat(resolved, &info) != 0 || !S_ISREG(info.st_mode)) return 404;
  path = resolved;
  return 0;
}

std::string_view content_type_for(std::string_view path) {
  const std::size_t dot = path.rfind('.');
  const std::string_view ext = dot == std::string_view::npos ? "" : path.substr(dot + 1);
  if (ext == "html") return "text/html; charset=utf-8";
  if (ext == "js" || ext == "mjs") return "text/javascript; charset=utf-8";
  if (ext == "css") return "text/css; charset=utf-8";
  if (ext == "wasm") return "application/wasm";
  if (ext == "json") return "application/json";
  if (ext == "svg") return "image/svg+xml";
  if (ext == "png") return "image/png";
  if (ext == "fcl" || ext == "fis" || ext == "txt" || ext == "csv") {
    return "text/plain; charset=utf-8";
  }
  return "application/octet-stream";
}

}  // namespace stiffis::studio
