#pragma once
// The HTTP/1.1 subset `stiffis studio` speaks: one request per connection (the answer closes
// it), read with bounded sizes and a deadline, and answers with Content-Length. No chunked
// bodies, no keep-alive, no TLS: the server binds 127.0.0.1 for one local browser.
// Host code (POSIX sockets, std::string). Not thread-safe per connection; blocking reads with
// poll() timeouts, so a silent client holds the server for at most the deadline.

#include <cstddef>
#include <map>
#include <string>
#include <string_view>

namespace stiffis::studio {

/// Bounds of one request.
struct RequestLimits {
  std::size_t max_head_bytes = 16 * 1024;  ///< request line and headers
  std::size_t max_body_bytes = 0;          ///< Content-Length above this is refused (413)
  int timeout_ms = 10000;                  ///< for the whole request
};

/// A parsed request.
struct HttpRequest {
  std::string method;                          ///< "GET", "POST", ...
  std::string target;                          ///< as sent, e.g. "/api/file" or "/a%20b.js"
  std::map<std::string, std::string> headers;  ///< names in lower case, values trimmed
  std::string body;                            ///< exactly Content-Length bytes

  /// The header `lower_case_name`, or "" when absent.
  [[nodiscard]] std::string header(const std::string& lower_case_name) const;
};

/// Read one request from `fd`. 0 on success; otherwise the HTTP status to answer with (400
/// malformed, 408 too slow, 413 body too large, 431 head too large, 501 chunked or other
/// unsupported framing) and `error` saying what; -1 when the peer closed before a request.
[[nodiscard]] int read_request(int fd, const RequestLimits& limits, HttpRequest& request,
                               std::string& error);

/// A complete response: status line, Content-Type, Content-Length, Connection: close, no
/// caching, `extra_headers` (each "Name: value\r\n"), then `body`.
[[nodiscard]] std::string http_response(int status, std::string_view content_type,
                                        std::string_view body, std::string_view extra_headers = {});

/// Write all of `data` to `fd` (retrying partial writes, no SIGPIPE); false when the peer is
/// gone or the deadline passes.
bool send_all(int fd, std::string_view data, int timeout_ms = 10000);

/// The reason phrase of `status` ("Not Found").
[[nodiscard]] std::string_view reason_phrase(int status);

}  // namespace stiffis::studio
