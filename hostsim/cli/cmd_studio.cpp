// `stiffis studio [FILE] [--port N] [--web-root DIR]`: serve the rule editor page (its engine is
// the core compiled to WebAssembly, build-wasm/studio/) on 127.0.0.1, hand it FILE (or the
// shipped rules) and save what it sends back to FILE, validated by `check`'s loader and
// written as `convert` writes. One connection at a time, one request per connection.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iostream>

#include <stiffis/text/diagnostic.h>

#include "args.h"
#include "commands.h"
#include "hostio/read_file.h"
#include "hostio/replace_file.h"
#include "loop/signals.h"
#include "rule_file.h"
#include "studio/server/http_message.h"
#include "studio/server/page_files.h"
#include "studio/wasm/json_writer.h"

namespace stiffis::cli {

namespace {

constexpr const char* kEpilog =
    R"(Prints `stiffis studio: http://127.0.0.1:PORT/` on stdout and serves until SIGINT
(Ctrl-C) or SIGTERM; it opens no browser. Only 127.0.0.1 is bound.
  GET /            the page (DIR/index.html) and the files beside it
  GET /api/file    {"name", "text", "shipped"}: FILE, or without FILE the shipped rules
  POST /api/save   the body is the new text of FILE: loaded first as `stiffis check` loads it;
                   a text that does not load is never written (400 with the diagnostic), a
                   good one replaces FILE atomically as `stiffis convert` writes (see its
                   --help). Without FILE: 409 (the page saves through the browser then).
                   Only from the page itself: a request whose Origin or Host is not this
                   server's is refused (403), so another web site cannot write FILE.
--web-root DIR  the page folder (default: build-wasm/studio/ of this source tree, built by
                `cmake --preset wasm && cmake --build --preset wasm`)
--port N        0 (default) takes a free port
Exit status: 0 stopped by a signal, 1 cannot serve (no page, port taken), 2 usage error.
Example:
  stiffis studio rules/ur5e_stability.fcl)";

constexpr int kSaveTimeoutMs = 10000;

struct Studio {
  std::string web_root;      ///< realpath of the page folder
  std::string file_path;     ///< FILE as given; empty: serving the shipped rules
  std::string shipped_path;  ///< the shipped rules, when no FILE
  int port = 0;              ///< the bound port
};

std::string executable_dir() {
  std::error_code ignored;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ignored);
  return exe.parent_path().string();
}

// The first of `candidates` that exists as a file (for folders: that holds index.html).
std::string first_existing(std::initializer_list<std::string> candidates, bool folder) {
  for (const std::string& c : candidates) {
    std::error_code ignored;
    if (std::filesystem::is_regular_file(folder ? c + "/index.html" : c, ignored)) return c;
  }
  return {};
}

std::string json_answer(const std::function<void(studio::JsonWriter&)>& fill) {
  studio::JsonWriter json;
  json.begin_object();
  fill(json);
  json.end_object();
  return json.text();
}

std::string json_error(std::string_view message) {
  return json_answer(
      [&](studio::JsonWriter& j) { j.key("ok").value(false).key("error").value(message); });
}

// Host must name this server (against DNS rebinding), and an Origin, which browsers send with
// every POST and every cross-origin request, must be this server's page (against another web
// site's page posting to 127.0.0.1). A client without Origin (curl, a test) is no browser page.
bool from_own_page(const studio::HttpRequest& request, const Studio& s) {
  const std::string port = std::to_string(s.port);
  const std::string host = request.header("host");
  if (host != "127.0.0.1:" + port && host != "localhost:" + port) return false;
  const std::string origin = request.header("origin");
  return origin.empty() || origin == "http://127.0.0.1:" + port ||
         origin == "http://localhost:" + port;
}

std::string get_file(const Studio& s) {
  const bool shipped = s.file_path.empty();
  const std::string path = shipped ? s.shipped_path : s.file_path;
  const std::string text = read_file(path);  // RuleFileError: caught by the caller
  return json_answer([&](studio::JsonWriter& j) {
    j.key("ok").value(true);
    j.key("name").value(std::filesystem::path(path).filename().string());
    j.key("text").value(text);
    j.key("shipped").value(shipped);
  });
}

// 0 written; otherwise the status, `body` the JSON answer either way.
int save_file(const Studio& s, const std::string& text, std::string& body) {
  if (s.file_path.empty()) {
    body = json_error("started without FILE (the shipped rules): nothing to save to");
    return 409;
  }
  try {
    const RuleFile loaded = load_rule_text(s.file_path, text);
    std::string reason;
    if (!hostio::replace_file(s.file_path, text, reason)) {
      body = json_error(s.file_path + ": cannot write: " + reason);
      return 500;
    }
    body = json_answer([&](studio::JsonWriter& j) {
      j.key("ok").value(true).key("bytes").value(static_cast<long long>(text.size()));
      j.key("rules").value(static_cast<long long>(loaded.system->rule_count));
    });
    std::cerr << "stiffis studio: saved " << s.file_path << " ("
              << count_of(loaded.system->rule_count, "rule") << ")\n";
    return 200;
  } catch (const RuleFileError& e) {
    // The loader's diagnostic, as `check` prints it, and its place for the page.
    fuzzy::System probe;
    fuzzy::Diagnostic error;
    (void)ruleformat::load(rule_format_for(s.file_path), text, probe, error);
    text::render_numbers(error);
    body = json_answer([&](studio::JsonWriter& j) {
      j.key("ok").value(false).key("error").value(e.what());
      j.key("diagnostics").begin_array().begin_object();
      j.key("line").value(static_cast<long long>(error.where.line));
      j.key("column").value(static_cast<long long>(error.where.column));
      j.key("severity").value("error").key("message").value(error.message());
      j.end_object().end_array();
    });
    std::cerr << "stiffis studio: refused to save " << s.file_path << ": " << e.what();
    return 400;
  }
}

std::string handle(const studio::HttpRequest& request, const Studio& s, int& status) {
  const bool head = request.method == "HEAD";
  if (request.target == "/api/file" || request.target == "/api/save") {
    if (!from_own_page(request, s)) {
      status = 403;
      return studio::http_response(403, "application/json",
                                   json_error("refused: not from this server's page"));
    }
    std::string body;
    if (request.target == "/api/file" && (request.method == "GET" || head)) {
      try {
        body = get_file(s);
        status = 200;
      } catch (const RuleFileError& e) {
        body = json_error(e.what());
        status = 500;
      }
    } else if (request.target == "/api/save" && request.method == "POST") {
      status = save_file(s, request.body, body);
    } else {
      status = 405;
      return studio::http_response(
          405, "application/json", json_error("method not allowed"),
          request.target == "/api/save" ? "Allow: POST\r\n" : "Allow: GET, HEAD\r\n");
    }
    return studio::http_response(status, "application/json", head ? std::string() : body);
  }
  if (request.method != "GET" && !head) {
    status = 405;
    return studio::http_response(405, "text/plain", "method not allowed\n", "Allow: GET, HEAD\r\n");
  }
  if (!from_own_page(request, s)) {
    status = 403;
    return studio::http_response(403, "text/plain", "refused: unexpected Host\n");
  }
  std::string path;
  status = studio::resolve_page_file(s.web_root, request.target, path);
  if (status != 0) {
    return studio::http_response(status, "text/plain",
                                 std::string(studio::reason_phrase(status)) + "\n");
  }
  std::string content;
  std::string reason;
  if (!hostio::read_file(path, {"page file", 64u << 20}, content, reason)) {
    status = 500;
    return studio::http_response(500, "text/plain", path + ": " + reason + "\n");
  }
  status = 200;
  return studio::http_response(200, studio::content_type_for(path), head ? std::string() : content);
}

void serve_one(int client, const Studio& s) {
  studio::RequestLimits limits;
  limits.max_body_bytes = hostio::kRuleFileLimit.max_bytes;
  limits.timeout_ms = kSaveTimeoutMs;
  studio::HttpRequest request;
  std::string error;
  const int read_status = studio::read_request(client, limits, request, error);
  if (read_status < 0) return;  // closed without a request (a browser's speculative socket)
  int status = read_status;
  std::string response;
  if (read_status != 0) {
    response = studio::http_response(read_status, "text/plain", error + "\n");
  } else {
    try {
      response = handle(request, s, status);
    } catch (const std::exception& e) {
      status = 500;
      response = studio::http_response(500, "text/plain", std::string(e.what()) + "\n");
    }
  }
  (void)studio::send_all(client, response);
  if (status >= 400) {
    std::cerr << "stiffis studio: " << request.method << " " << request.target << ": " << status
              << (error.empty() ? "" : " (" + error + ")") << "\n";
  }
}

int listen_on(int port, int& bound_port, std::string& error) {
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    error = std::string("socket: ") + std::strerror(errno);
    return -1;
  }
  const int yes = 1;
  (void)setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  if (bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || listen(fd, 8) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
    error = "127.0.0.1:" + std::to_string(port) + ": " + std::strerror(errno);
    close(fd);
    return -1;
  }
  bound_port = ntohs(address.sin_port);
  return fd;
}

}  // namespace

int run_studio(int argc, char** argv) {
  ArgParser parser("stiffis studio", "[FILE] [--port N] [--web-root DIR]",
                   "Serve the rule editor (the core in WebAssembly) on 127.0.0.1 for FILE, or "
                   "for the shipped rules without FILE, and save the page's edits to FILE.");
  parser.positional("FILE", "rule file to edit and save (.fcl or .fis)", /*required=*/false)
      .option("port", "N", "TCP port on 127.0.0.1 (0: a free one)")
      .option("web-root", "DIR", "the page folder (default: the wasm build's)")
      .epilog(kEpilog);
  return run_command(parser, argc, argv, [](const ParsedArgs& args) {
    Studio s;
    const int port =
        static_cast<int>(parse_integer_arg(args.value_or("port", "0"), "--port", 0, 65535));
    if (!args.positionals().empty()) {
      s.file_path = args.positionals()[0];
      (void)load_rule_file(s.file_path);  // usage error for the extension, RuleFileError else
    } else {
      s.shipped_path = first_existing(
          {executable_dir() + "/../share/stiffis/rules/ur5e_stability.fcl", STIFFIS_SHIPPED_RULES},
          false);
      if (s.shipped_path.empty()) throw std::runtime_error("the shipped rules are not found");
    }
    const std::string root =
        args.has("web-root")
            ? first_existing({*args.value("web-root")}, true)
            : first_existing(
                  {executable_dir() + "/../../build-wasm/studio", STIFFIS_STUDIO_WEB_ROOT}, true);
    if (root.empty()) {
      throw std::runtime_error("no studio page (index.html) in " +
                               (args.has("web-root")
                                    ? *args.value("web-root")
                                    : std::string(STIFFIS_STUDIO_WEB_ROOT) +
                                          ": build it with `cmake --preset wasm && cmake --build "
                                          "--preset wasm`, or give --web-root DIR"));
    }
    s.web_root = std::filesystem::canonical(root).string();
    firmware::ControlSignals signals;
    if (!signals.open()) throw std::runtime_error(std::string("signalfd: ") + std::strerror(errno));
    std::string error;
    const int listener = listen_on(port, s.port, error);
    if (listener < 0) throw std::runtime_error(error);
    std::printf("stiffis studio: http://127.0.0.1:%d/\n", s.port);
    std::fflush(stdout);
    std::cerr << "stiffis studio: page " << s.web_root << ", rules "
              << (s.file_path.empty() ? s.shipped_path + " (read-only)" : s.file_path)
              << "; Ctrl-C stops\n";
    while (true) {
      pollfd fds[2] = {{listener, POLLIN, 0}, {signals.fd(), POLLIN, 0}};
      if (poll(fds, 2, -1) < 0 && errno != EINTR) {
        close(listener);
        throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
      }
      if (fds[1].revents != 0 && signals.wait(0) == firmware::SignalEvent::kStop) break;
      if ((fds[0].revents & POLLIN) == 0) continue;
      const int client = accept4(listener, nullptr, nullptr, SOCK_CLOEXEC);
      if (client < 0) continue;  // the peer gave up already, or out of descriptors for now
      serve_one(client, s);
      close(client);
    }
    close(listener);
    std::cerr << "stiffis studio: stopped by " << signals.last_signal_name() << "\n";
    return 0;
  });
}

}  // namespace stiffis::cli
