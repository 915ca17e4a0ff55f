#!/usr/bin/env python3
"""`stiffis studio` end to end: the real program on port 0, driven over HTTP (stdlib only).

usage: studio_server_test.py STIFFIS RULES_FCL TMP_DIR

It serves a page folder made here (so the test needs no wasm build), hands out FILE, refuses a
text that does not load (FILE untouched, the diagnostic at its line), writes a good one (which
`stiffis check` then loads), refuses paths out of the page folder and requests from another
origin, falls back to the shipped rules without FILE (read-only), and stops on SIGTERM and
SIGINT with exit status 0. Exit 0 when every check holds; each failure is printed.
"""
# readme-tests: studio-server
import http.client
import json
import os
import shutil
import signal
import subprocess
import sys
import time

STIFFIS, RULES, TMP = sys.argv[1], sys.argv[2], sys.argv[3]
failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print("FAIL: " + what)


class Server:
    def __init__(self, *args):
        self.process = subprocess.Popen([STIFFIS, "studio", *args], stdout=subprocess.PIPE,
                                        stderr=subprocess.PIPE, text=True)
        line = self.process.stdout.readline()  # printed and flushed before serving
        prefix = "stiffis studio: http://127.0.0.1:"
        if not line.startswith(prefix):
            raise SystemExit("no URL line, got %r; stderr: %s" % (line, self.process.stderr.read()))
        self.port = int(line[len(prefix):].rstrip("/\n"))

    def request(self, method, target, body=None, headers=None):
        connection = http.client.HTTPConnection("127.0.0.1", self.port, timeout=10)
        connection.putrequest(method, target, skip_accept_encoding=True)  # target sent as is
        for name, value in (headers or {}).items():
            connection.putheader(name, value)
        if body is not None and "Content-Length" not in (headers or {}):
            connection.putheader("Content-Length", str(len(body)))
        connection.endheaders(body)
        response = connection.getresponse()
        data = response.read()
        connection.close()
        return response.status, response.getheader("Content-Type"), data

    def stop(self, sig):
        self.process.send_signal(sig)
        try:
            code = self.process.wait(timeout=5)
        except subprocess.TimeoutExpired:
            self.process.kill()
            code = None
        return code, self.process.stderr.read()


work = os.path.join(TMP, "studio_server_test")
shutil.rmtree(work, ignore_errors=True)
web = os.path.join(work, "web")
os.makedirs(os.path.join(web, "sub"))
with open(os.path.join(web, "index.html"), "w") as f:
    f.write("<!doctype html><title>studio test page</title>\n")
with open(os.path.join(web, "sub", "app.js"), "w") as f:
    f.write("console.log('app');\n")
with open(os.path.join(work, "secret.txt"), "w") as f:
    f.write("outside the page folder\n")
os.symlink(os.path.join(work, "secret.txt"), os.path.join(web, "link.txt"))
target = os.path.join(work, "edited.fcl")
shutil.copyfile(RULES, target)
with open(RULES) as f:
    original = f.read()

server = Server(target, "--port", "0", "--web-root", web)
try:
    status, kind, body = server.request("GET", "/")
    check(status == 200 and b"studio test page" in body and kind.startswith("text/html"),
          "GET / serves index.html (%s %s)" % (status, kind))
    status, kind, body = server.request("GET", "/sub/app.js?v=1")
    check(status == 200 and kind.startswith("text/javascript"), "GET /sub/app.js (%s %s)" % (status, kind))
    status, _, body = server.request("GET", "/api/file")
    answer = json.loads(body)
    check(status == 200 and answer["name"] == "edited.fcl" and answer["text"] == original
          and answer["shipped"] is False, "GET /api/file gives FILE's name and text")

    for path in ["/../secret.txt", "/%2e%2e/secret.txt", "/sub/../../secret.txt", "/sub/%2E%2E/%2e%2e/secret.txt",
                 "/..%2fsecret.txt", "/link.txt", "/%00index.html", "/sub\\..\\..\\secret.txt", "secret.txt"]:
        status, _, body = server.request("GET", path)
        check(status in (403, 404) and b"outside the page folder" not in body,
              "GET %s refused (got %s)" % (path, status))
    status, _, _ = server.request("GET", "/nope.js")
    check(status == 404, "a missing page file is 404 (%s)" % status)

    bad = original.replace("stiffness IS high AND deformation IS low AND damping IS low",
                           "stiffness IS hihg AND deformation IS low AND damping IS low", 1)
    check(bad != original, "the bad text differs")
    status, _, body = server.request("POST", "/api/save", bad.encode(), {"Content-Type": "text/plain"})
    answer = json.loads(body)
    bad_line = bad[:bad.index("hihg")].count("\n") + 1
    check(status == 400 and answer["ok"] is False and answer["diagnostics"][0]["line"] == bad_line
          and "unknown term 'hihg'" in answer["diagnostics"][0]["message"],
          "a text that does not load is refused at its line %d (%s %s)" % (bad_line, status, body[:200]))
    with open(target) as f:
        check(f.read() == original, "the refused text was not written")

    good = original.replace("THEN stability IS high;  (* LLL", "THEN stability IS moderate;  (* LLL", 1)
    check(good != original, "the good text differs")
    status, _, body = server.request("POST", "/api/save", good.encode(),
                                     {"Origin": "http://127.0.0.1:%d" % server.port})
    check(status == 200 and json.loads(body) == {"ok": True, "bytes": len(good.encode()), "rules": 27},
          "a good text is saved (%s %s)" % (status, body[:200]))
    with open(target) as f:
        check(f.read() == good, "FILE holds the saved text")
    checked = subprocess.run([STIFFIS, "check", target], capture_output=True, text=True)
    check(checked.returncode == 0, "stiffis check passes on the saved file: " + checked.stdout + checked.stderr)

    status, _, _ = server.request("POST", "/api/save", original.encode(), {"Origin": "http://evil.example"})
    check(status == 403, "a POST from another origin is refused (%s)" % status)
    status, _, _ = server.request("GET", "/api/file", headers={"Host": "evil.example:%d" % server.port})
    check(status == 403, "another Host is refused (%s)" % status)
    with open(target) as f:
        check(f.read() == good, "the refused POSTs wrote nothing")
    status, _, _ = server.request("POST", "/api/save", b"x" * 16, {"Content-Length": str(64 << 20)})
    check(status == 413, "a body above the rule-file limit is refused (%s)" % status)
    status, _, _ = server.request("GET", "/", headers={"X-Big": "y" * 20000})
    check(status == 431, "a request head above 16 KiB is refused (%s)" % status)
    status, _, _ = server.request("DELETE", "/api/save")
    check(status == 405, "DELETE is not allowed (%s)" % status)
finally:
    code, log = server.stop(signal.SIGTERM)
check(code == 0 and "stopped by SIGTERM" in log, "SIGTERM stops it cleanly (exit %s): %s" % (code, log))

# Without FILE: the shipped rules, and nothing to save to.
server = Server("--web-root", web)
try:
    status, _, body = server.request("GET", "/api/file")
    answer = json.loads(body)
    check(status == 200 and answer["name"] == "ur5e_stability.fcl" and answer["shipped"] is True
          and answer["text"] == original, "without FILE, /api/file is the shipped rules")
    status, _, _ = server.request("POST", "/api/save", original.encode())
    check(status == 409, "without FILE, a save is refused (%s)" % status)
finally:
    code, log = server.stop(signal.SIGINT)
check(code == 0 and "stopped by SIGINT" in log, "SIGINT stops it cleanly (exit %s)" % code)

for args, expected in ((["--port", "70000", "--web-root", web], 2), ([target, "--web-root", work], 1),
                       ([os.path.join(work, "missing.fcl"), "--web-root", web], 1)):
    run = subprocess.run([STIFFIS, "studio", *args], capture_output=True, text=True, timeout=10)
    check(run.returncode == expected and run.stderr.strip(),
          "stiffis studio %s exits %d with a message (got %d: %s)" % (" ".join(args), expected,
                                                                      run.returncode, run.stderr.strip()))

print("%d failures" % len(failures))
sys.exit(1 if failures else 0)
