#include "http_message.h"

#include <poll.h>
#include <sys/socket.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>

namespace stiffis::studio {

namespace {

using Clock = std::chrono::steady_clock;

int remaining_ms(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  return left.count() > 0 ? static_cast<int>(left.count()) : 0;
}

// Append what arrives within the deadline: >0 bytes read, 0 peer closed, -1 timeout or error.
long receive_some(int fd, std::string& into, Clock::time_point deadline) {
  pollfd p{fd, POLLIN, 0};
  const int ready = poll(&p, 1, remaining_ms(deadline));
  if (ready <= 0) return -1;
  char buffer[16384];
  const ssize_t n = recv(fd, buffer, sizeof buffer, 0);
  if (n < 0) return errno == EINTR ? receive_some(fd, into, deadline) : -1;
  into.append(buffer, static_cast<std::size_t>(n));
  return n;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

// The request line and headers of `head` (without the blank line); false with `error`.
bool parse_head(std::string_view head, HttpRequest& request, std::string& error) {
  std::size_t end = head.find("\r\n");
  const std::string_view line = head.substr(0, end);
  const std::size_t sp1 = line.find(' ');
  const std::size_t sp2 = sp1 == std::string_view::npos ? sp1 : line.find(' ', sp1 + 1);
  if (sp2 == std::string_view::npos || line.substr(sp2 + 1).substr(0, 7) != "HTTP/1.") {
    error = "malformed request line";
    return false;
  }
  request.method = std::string(line.substr(0, sp1));
  request.target = std::string(line.substr(sp1 + 1, sp2 - sp1 - 1));
  while (end != std::string_view::npos) {
    const std::size_t start = end + 2;
    end = head.find("\r\n", start);
    const std::string_view field =
        head.substr(start, end == std::string_view::npos ? end : end - start);
    if (field.empty()) continue;
    const std::size_t colon = field.find(':');
    if (colon == std::string_view::npos || colon == 0) {
      error = "malformed header line";
      return false;
    }
    request.headers[lower(field.substr(0, colon))] = std::string(trim(field.substr(colon + 1)));
  }
  return true;
}

}  // namespace

std::string HttpRequest::header(const std::string& lower_case_name) const {
  const auto found = headers.find(lower_case_name);
  return found == headers.end() ? std::string() : found->second;
}

int read_request(int fd, const RequestLimits& limits, HttpRequest& request, std::string& error) {
  const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(limits.timeout_ms);
  std::string data;
  std::size_t head_end = std::string::npos;
  while ((head_end = data.find("\r\n\r\n")) == std::string::npos) {
    if (data.size() > limits.max_head_bytes) {
      error = "request head larger than " + std::to_string(limits.max_head_bytes) + " bytes";
      return 431;
    }
    const long n = receive_some(fd, data, deadline);
    if (n == 0 && data.empty()) return -1;
    if (n <= 0) {
      error = n == 0 ? "connection closed inside the request head" : "request head too slow";
      return n == 0 ? 400 : 408;
    }
  }
  if (head_end > limits.max_head_bytes) {
    error = "request head larger than " + std::to_string(limits.max_head_bytes) + " bytes";
    return 431;
  }
  if (!parse_head(std::string_view(data).substr(0, head_end), request, error)) return 400;
  if (!request.header("transfer-encoding").empty()) {
    error = "Transfer-Encoding is not supported: send Content-Length";
    return 501;
  }
  std::size_t length = 0;
  const std::string length_text = request.header("content-length");
  if (!length_text.empty()) {
    char* end = nullptr;
    errno = 0;
    const unsigned long long value = std::strtoull(length_text.c_str(), &end, 10);
    if (errno != 0 || *end != '\0' || length_text.front() == '-') {
      error = "malformed Content-Length '" + length_text + "'";
      return 400;
    }
    if (value > limits.max_body_bytes) {
      error = "body of " + length_text + " bytes is larger than the " +
              std::to_string(limits.max_body_bytes) + "-byte limit";
      return 413;
    }
    length = static_cast<std::size_t>(value);
  }
  request.body = data.substr(head_end + 4);
  while (request.body.size() < length) {
    const long n = receive_some(fd, request.body, deadline);
    if (n <= 0) {
      error = n == 0 ? "connection closed inside the body" : "request body too slow";
      return n == 0 ? 400 : 408;
    }
  }
  if (request.body.size() > length) {
    error = "more bytes than Content-Length (one request per connection)";
    return 400;
  }
  return 0;
}

std::string_view reason_phrase(int status) {
  switch (status) {
    case 200:
      return "OK";
    case 400:
      return "Bad Request";
    case 403:
      return "Forbidden";
    case 404:
      return "Not Found";
    case 405:
      return "Method Not Allowed";
    case 408:
      return "Request Timeout";
    case 409:
      return "Conflict";
    case 413:
      return "Content Too Large";
    case 431:
      return "Request Header Fields Too Large";
    case 500:
      return "Internal Server Error";
    case 501:
      return "Not Implemented";
    default:
      return "Status";
  }
}

std::string http_response(int status, std::string_view content_type, std::string_view body,
                          std::string_view extra_headers) {
  std::string out = "HTTP/1.1 " + std::to_string(status) + " ";
  out.append(reason_phrase(status)).append("\r\nContent-Type: ").append(content_type);
  out.append("\r\nContent-Length: ").append(std::to_string(body.size()));
  out.append("\r\nConnection: close\r\nCache-Control: no-store\r\n");
  out.append("X-Content-Type-Options: nosniff\r\n").append(extra_headers).append("\r\n");
  out.append(body);
  return out;
}

bool send_all(int fd, std::string_view data, int timeout_ms) {
  const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(timeout_ms);
  while (!data.empty()) {
    const ssize_t n = send(fd, data.data(), data.size(), MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      pollfd p{fd, POLLOUT, 0};
      if (poll(&p, 1, remaining_ms(deadline)) <= 0) return false;
      continue;
    }
    if (n <= 0) return false;
    data.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

}  // namespace stiffis::studio
