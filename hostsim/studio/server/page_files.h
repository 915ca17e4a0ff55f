#pragma once
// Which file of the page folder a request names, for `stiffis studio`'s static files: never one
// outside the folder. A target is refused (403) when, once its query is dropped and its %XX
// escapes decoded, it holds a ".." or "." segment, a backslash or a NUL, or when the file it
// names resolves, symbolic links followed, to a path outside the folder's own resolved path.
// Host code (realpath, stat). Cost: one realpath and one stat per request.

#include <string>
#include <string_view>

namespace stiffis::studio {

/// The resolved path of the file `target` names inside `root` (itself a realpath): "/" and a
/// folder name take its index.html. 0 with `path` set; 403 refused as above; 404 no such file.
[[nodiscard]] int resolve_page_file(const std::string& root, std::string_view target,
                                    std::string& path);

/// The Content-Type of a page file by its extension (application/wasm for .wasm, which
/// WebAssembly.instantiateStreaming requires), application/octet-stream when unknown.
[[nodiscard]] std::string_view content_type_for(std::string_view path);

}  // namespace stiffis::studio
