#!/usr/bin/env python3
"""The studio page (hostsim/studio/web) in headless Chromium, served by the real `stiffis studio`
with the real WebAssembly core, in one browser session:

  1. load the shipped rules (a copy, so saving cannot touch the tree), time the first render;
     every control has a label;
  2. declare the study's trends, change rule MHM's conclusion in the grid: a trend warning appears
     on its cell (there is none before);
  3. drag one membership-function vertex, then move it by an arrow key: its typed parameter and
     the engine's model follow;
  4. the diff against the file as the writer prints it is the two edited lines; save through the
     server; `stiffis check` accepts the saved file, which is the page's text;
  5. evaluate 500 inputs in the page (core.evaluateMany) and with `stiffis eval` on the saved
     file: identical to the last bit (the doubles' hex); the shipped file's answers differ;
     then the study's third posture in the posture panel: the page's kernel against `stiffis
     stiffness`, its rule inputs through `stiffis eval` against the page's rule output;
  6. time slider moves (rule viewer + 41x41 surface redraw, performance.now() in the page);
  7. a screenshot of each panel;
  8. a save the server refuses shows its diagnostic, and the file stays as it was;
  9. a malformed file opened through the file input shows its diagnostic at the line and
     column `stiffis check` gives;
 10. the page's own helpers on random data: the line diff's hunks rebuild the edited text with
     the fewest changed lines (an independent LCS), and every contour segment ends on its level;
 11. the page opened as file://: the engine starts (its .wasm from the base64 copy beside it)
     and the shipped file opened through the file input loads.

Timings are printed, never asserted. Screenshots go to --out, or to the folder named by
STIFFIS_STUDIO_SCREENSHOTS (docs/images to regenerate the README's), never to the tree by default.
"""
import argparse
import csv
import io
import os
import random
import re
import shutil
import statistics
import struct
import subprocess
import sys
import tempfile
import time
import traceback

from selenium import webdriver
from selenium.common.exceptions import TimeoutException
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.support.ui import Select, WebDriverWait

TRENDS = "stability:+stiffness,-deformation,-damping"  # the study's stated trends (README)
EVAL_COUNT = 500  # readme-tests: studio-page 500
DRAG_PX = 40  # readme-tests: studio-page 40
# The pointer lands on whole pixels: the handle's centre and the move each round by up to one.
DRAG_TOLERANCE_PX = 2  # readme-tests: studio-page 2
# Rule MHM's line and term moderate's line.
EDITED_LINES = 2  # readme-tests: studio-page 2
SLIDER_MOVES = 40
PAGE_LOADS = 3  # the first load and two reloads: their median first-render time is printed

failures = []

# Run in the page: random edits of random line lists, diffed, rebuilt from the hunks alone and
# counted against an LCS computed here; random grids contoured, each segment end interpolated
# along its cell edge.
HELPER_CHECKS = """
let seed = 13;
const rand = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
const pick = (n) => Math.floor(rand() * n);
let diffBad = 0;
const diffCases = 300;  // readme-tests: studio-page 300
for (let k = 0; k < diffCases; k++) {
  const a = Array.from({length: 1 + pick(30)}, () => 'line ' + pick(5));
  const b = a.slice();
  for (let e = 1 + pick(6); e > 0; e--) {
    const i = pick(b.length + 1), r = rand();
    if (r < 0.35) b.splice(i, 1); else if (r < 0.7) b.splice(i, 0, 'new ' + k); else b[i] = 'changed';
  }
  const d = Studio.lineDiff(a.join('\\n'), b.join('\\n'), 2);
  const out = [];
  let next = 1;
  for (const h of d.hunks) {
    const first = h.lines.find((l) => l.lineA).lineA;
    while (next < first) out.push(a[next++ - 1]);
    for (const l of h.lines) {
      if (l.op !== '-') out.push(l.text);
      if (l.op !== '+') next = l.lineA + 1;
    }
  }
  while (next <= a.length) out.push(a[next++ - 1]);
  // A text's lines as the diff sees them: an empty text is one empty line.
  const A = a.join('\\n').split('\\n'), B = b.join('\\n').split('\\n');
  const lcs = Array.from({length: A.length + 1}, () => new Array(B.length + 1).fill(0));
  for (let i = 1; i <= A.length; i++)
    for (let j = 1; j <= B.length; j++)
      lcs[i][j] = A[i - 1] === B[j - 1] ? lcs[i - 1][j - 1] + 1 : Math.max(lcs[i - 1][j], lcs[i][j - 1]);
  const fewest = A.length + B.length - 2 * lcs[A.length][B.length];
  if (out.join('\\n') !== b.join('\\n') || d.added + d.removed !== fewest) diffBad++;
}
let segments = 0, mixedCells = 0, contourBad = 0;
for (let k = 0; k < 20; k++) {  // readme-tests: studio-page 20
  const nx = 5 + pick(20), ny = 5 + pick(20);
  const z = Float64Array.from({length: nx * ny}, () => rand());
  const level = 0.2 + 0.6 * rand();
  for (let iy = 0; iy + 1 < ny; iy++)
    for (let ix = 0; ix + 1 < nx; ix++) {
      const c = [z[iy * nx + ix], z[iy * nx + ix + 1], z[(iy + 1) * nx + ix], z[(iy + 1) * nx + ix + 1]];
      if (c.some((v) => v > level) && c.some((v) => v <= level)) mixedCells++;
    }
  const at = (ix, iy) => z[iy * nx + ix];
  for (const s of Studio.contours(z, nx, ny, level)) {
    segments++;
    for (const [x, y] of [[s[0], s[1]], [s[2], s[3]]]) {
      const onX = Number.isInteger(y), ix = Math.min(Math.floor(x), nx - 2), iy = Math.min(Math.floor(y), ny - 2);
      const v = onX ? at(ix, y) + (x - ix) * (at(ix + 1, y) - at(ix, y))
                    : at(x, iy) + (y - iy) * (at(x, iy + 1) - at(x, iy));
      if (!(Math.abs(v - level) <= 1e-9)) contourBad++;  // readme-tests: studio-page 1e-9
    }
  }
}
return {diffBad, diffCases, segments, mixedCells, contourBad};
"""


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what, flush=True)
    if not condition:
        failures.append(what)
    return condition


def hex_of(x):
    return struct.pack(">d", x).hex()


class Studio:
    """`stiffis studio FILE --port 0` and the URL it prints."""

    def __init__(self, stiffis, rule_file, web_root, log_path):
        # Its log (a line per save) to a file: a pipe nobody reads could fill and stall it.
        self.log = open(log_path, "w")
        self.process = subprocess.Popen([stiffis, "studio", rule_file, "--port", "0", "--web-root", web_root],
                                        stdout=subprocess.PIPE, stderr=self.log, text=True)
        line = self.process.stdout.readline()
        match = re.match(r"stiffis studio: (http://127\.0\.0\.1:\d+/)", line)
        if not match:
            self.stop()
            with open(log_path) as f:
                raise SystemExit(f"stiffis studio did not print its URL: {line!r} {f.read()!r}")
        self.url = match.group(1)

    def stop(self):
        self.process.terminate()
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
        self.log.close()


def browser():
    options = webdriver.ChromeOptions()
    options.binary_location = shutil.which("chromium") or "/usr/bin/chromium"
    options.add_argument("--headless=new")
    options.add_argument("--window-size=1400,2400")
    options.add_argument("--disable-gpu")
    if os.geteuid() == 0:
        options.add_argument("--no-sandbox")  # Chromium refuses to run as root with its sandbox
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(service=Service(shutil.which("chromedriver") or "/usr/bin/chromedriver"), options=options)


def by_label(driver, text):
    """The control whose <label> says `text` (the page labels every control), else the first
    whose label contains it."""
    labels = driver.find_elements(By.XPATH, f'//label[normalize-space(.)="{text}"]') or \
        driver.find_elements(By.XPATH, f'//label[contains(normalize-space(.), "{text}")]')
    if not labels:
        raise AssertionError(f"no control labelled {text!r}")
    return driver.find_element(By.ID, labels[0].get_attribute("for"))


def wait_ready(driver, timeout=30):
    WebDriverWait(driver, timeout).until(lambda d: d.execute_script("return document.body.dataset.ready === 'true'"))


def run(command, **kw):
    return subprocess.run(command, capture_output=True, text=True, **kw)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--stiffis", required=True)
    parser.add_argument("--web-root", required=True, help="the wasm build's page folder")
    parser.add_argument("--source", required=True, help="the repository")
    parser.add_argument("--out", required=True, help="scratch folder (screenshots by default)")
    args = parser.parse_args()
    # The browser's file input takes absolute paths only.
    args.source, args.out = os.path.abspath(args.source), os.path.abspath(args.out)
    if not os.path.isfile(os.path.join(args.web_root, "stiffis_core.wasm")):
        raise SystemExit(f"{args.web_root}: no stiffis_core.wasm; build it: "
                         "cmake --preset wasm && cmake --build --preset wasm")
    shots = os.environ.get("STIFFIS_STUDIO_SCREENSHOTS") or os.path.join(args.out, "images")
    os.makedirs(shots, exist_ok=True)
    work = tempfile.mkdtemp(prefix="studio-test-", dir=args.out if os.path.isdir(args.out) else None)
    shipped = os.path.join(args.source, "rules", "ur5e_stability.fcl")
    rule_file = os.path.join(work, "ur5e_stability.fcl")
    shutil.copyfile(shipped, rule_file)

    started = time.monotonic()
    server = Studio(args.stiffis, rule_file, args.web_root, os.path.join(work, "studio.log"))
    driver = browser()
    try:
        steps(driver, server, args, rule_file, shipped, shots, work)
    except Exception:  # a step that cannot go on (a wait timed out): the run fails, saying where
        traceback.print_exc()
        failures.append("a step raised (traceback above)")
    finally:
        logs = [e for e in driver.get_log("browser") if e["level"] == "SEVERE" and "favicon" not in e["message"]]
        driver.quit()
        server.stop()
        for e in logs:
            print("browser console:", e["message"])
    print(f"browser session: {time.monotonic() - started:.1f} s wall")
    if failures:
        print(f"{len(failures)} failed: " + "; ".join(failures) + f" (files and the server's log: {work})")
        return 1
    shutil.rmtree(work)
    print("all passed")
    return 0


def steps(driver, server, args, rule_file, shipped, shots, work):
    # 1. Load, and time the first full render (ms from navigation start, in the page).
    loads = []
    for k in range(PAGE_LOADS):
        driver.get(server.url) if k == 0 else driver.refresh()
        wait_ready(driver)
        loads.append(driver.execute_script("return [Studio.perf.coreReadyMs, Studio.perf.firstRenderMs]"))
    check(driver.find_element(By.ID, "status").text.endswith("loaded"), "the shipped file loads")
    model = driver.execute_script("return Studio.state.model")
    check(model is not None and len(model["rules"]) == 27 and model["grid"]["isGrid"], "27 rules, a grid")
    unlabelled = driver.execute_script(
        """return [...document.querySelectorAll('input, select, textarea, button')]
             .filter((c) => !(c.id && document.querySelector(`label[for="${c.id}"]`)) &&
                            !(c.tagName === 'BUTTON' && c.textContent.trim()))
             .map((c) => c.id || c.outerHTML.slice(0, 60));""")
    controls = driver.execute_script("return document.querySelectorAll('input, select, textarea, button').length")
    check(not unlabelled, f"{controls} controls, each with a <label> (buttons: their text); unlabelled: {unlabelled}")
    print("page load to first full render: " + ", ".join(f"{r:.0f} ms (engine ready {c:.0f} ms)" for c, r in loads) +
          f"; median {statistics.median(r for _, r in loads):.0f} ms")

    # 2. Trends declared: no warning; MHM less -> high breaks -deformation and -damping.
    trends = by_label(driver, "Trends")
    trends.send_keys(TRENDS)
    lint_kinds = lambda: [li.get_attribute("data-kind") for li in driver.find_elements(By.CSS_SELECTOR, "#lint-list li")]
    check("trend" not in lint_kinds(), "no trend warning for the shipped rules")
    mhm = by_label(driver, "Rule MHM")
    before = Select(mhm).first_selected_option.text
    Select(mhm).select_by_visible_text("high")
    WebDriverWait(driver, 5).until(lambda d: "trend" in lint_kinds())
    mhm = by_label(driver, "Rule MHM")  # the grid is redrawn after the edit
    cell = mhm.find_element(By.XPATH, "./ancestor::td")
    trend_text = [li.text for li in driver.find_elements(By.CSS_SELECTOR, '#lint-list li[data-kind="trend"]')]
    check(before == "less" and "lint-trend" in cell.get_attribute("class"),
          f"MHM {before} -> high: trend warning on its cell ({len(trend_text)} trend warnings: {trend_text[0][:90]}...)")

    # 3. Drag the output term 'moderate''s peak DRAG_PX right.
    handle = driver.find_element(By.CSS_SELECTOR, 'circle[aria-label="stability moderate b (peak) handle"]')
    field = by_label(driver, "stability moderate b (peak)")
    peak_before = float(field.get_attribute("value"))
    plot = handle.find_element(By.XPATH, "./ancestor::*[name()='svg']")
    out = model["outputs"][0]
    # The plot's x axis spans the range over 412 of its 460 user units (mf_editor.js margins).
    per_px = (out["max"] - out["min"]) / (412 * plot.size["width"] / 460)
    ActionChains(driver).click_and_hold(handle).move_by_offset(DRAG_PX, 0).release().perform()
    peak_after = float(by_label(driver, "stability moderate b (peak)").get_attribute("value"))
    engine_peak = driver.execute_script("return Studio.state.core.model().outputs[0].terms[1].params[1]")
    check(abs((peak_after - peak_before) - DRAG_PX * per_px) <= DRAG_TOLERANCE_PX * per_px and engine_peak == peak_after,
          f"dragged {DRAG_PX} px: moderate's peak {peak_before} -> {peak_after} (expected +{DRAG_PX * per_px:.3f}), "
          f"the engine has {engine_peak}")

    # The keyboard: the focused handle moves by a hundredth of the range per arrow key.
    handle = driver.find_element(By.CSS_SELECTOR, 'circle[aria-label="stability moderate b (peak) handle"]')
    handle.send_keys(Keys.ARROW_RIGHT)
    peak_key = float(by_label(driver, "stability moderate b (peak)").get_attribute("value"))
    step = (out["max"] - out["min"]) / 100
    check(abs(peak_key - (peak_after + step)) <= 1e-12 * out["max"],
          f"arrow key on the focused handle: {peak_after} -> {peak_key} (+{step:.6g}, a hundredth of the range)")
    peak_after = peak_key

    # 4. The diff before saving: against the file as the writer prints it, exactly the two edited
    # lines (rule MHM, term moderate); the screenshot shows it. Then save through the server: the
    # saved file is the page's text and passes `stiffis check`.
    diff_summary = driver.find_element(By.ID, "diff-summary").text
    Select(by_label(driver, "Compare with")).select_by_value("rewritten")
    edits = driver.find_element(By.ID, "diff-summary").text
    changed = [line.text for line in driver.find_elements(By.CSS_SELECTOR, "#diff-view .diff-add, #diff-view .diff-del")]
    check(edits.endswith(f"{EDITED_LINES} lines added, {EDITED_LINES} removed, in {EDITED_LINES} hunks") and
          sum("RULE 17" in line and "stability IS high" in line for line in changed if line.startswith("+")) == 1 and
          sum("moderate" in line and repr(peak_after)[:8] in line for line in changed if line.startswith("+")) == 1,
          f"diff against the rewritten file: {edits}")
    diff_panel = driver.find_element(By.ID, "panel-diff")
    driver.execute_script("arguments[0].scrollIntoView()", diff_panel)
    diff_panel.screenshot(os.path.join(shots, "studio-diff.png"))
    Select(by_label(driver, "Compare with")).select_by_value("disk")
    driver.find_element(By.ID, "save-button").click()
    WebDriverWait(driver, 10).until(lambda d: d.find_element(By.ID, "save-result").text != "")
    result = driver.find_element(By.ID, "save-result").text
    page_text = driver.execute_script("return Studio.state.text")
    with open(rule_file) as f:
        saved = f.read()
    checked = run([args.stiffis, "check", rule_file, "--trends", TRENDS])
    check(result.startswith("saved") and saved == page_text, f"saved through the server ({diff_summary}): {result}")
    check(checked.returncode == 0, f"stiffis check on the saved file: exit {checked.returncode}, "
          f"{(checked.stdout + checked.stderr).strip().splitlines()[-1]}")

    # 5. 500 inputs, in the page and in `stiffis eval`, compared as the doubles' bits. A tenth of
    # each range beyond both ends: the clamping is compared too.
    rng = random.Random(13)
    rows = [[rng.uniform(v["min"] - 0.1 * (v["max"] - v["min"]), v["max"] + 0.1 * (v["max"] - v["min"])) for v in model["inputs"]]
            for _ in range(EVAL_COUNT)]
    page = driver.execute_script(
        """const out = Studio.state.core.evaluateMany(new Float64Array(arguments[0]), arguments[1]);
           const view = new DataView(new ArrayBuffer(8));
           return Array.from(out, (v) => { view.setFloat64(0, v); return view.getBigUint64(0).toString(16).padStart(16, '0'); });""",
        [x for row in rows for x in row], EVAL_COUNT)
    names = [v["name"] for v in model["inputs"]]
    table = ",".join(names) + "\n" + "".join(",".join(repr(x) for x in row) + "\n" for row in rows)

    def cli(path):
        r = run([args.stiffis, "eval", path], input=table)
        if r.returncode != 0:
            raise SystemExit(f"stiffis eval {path}: {r.stderr}")
        return [hex_of(float(rec[out["name"]])) for rec in csv.DictReader(io.StringIO(r.stdout))]

    native = cli(rule_file)
    same = sum(p == n for p, n in zip(page, native))
    first_diff = next((i for i, (p, n) in enumerate(zip(page, native)) if p != n), None)
    check(len(page) == len(native) == EVAL_COUNT and same == EVAL_COUNT,
          f"evaluateMany vs stiffis eval on the saved file: {same}/{EVAL_COUNT} identical to the bit" +
          ("" if first_diff is None else f" (first difference at row {first_diff}: {page[first_diff]} vs {native[first_diff]})"))
    unedited = sum(p != n for p, n in zip(page, cli(shipped)))
    check(unedited > 0, f"the shipped (unedited) file differs at {unedited}/{EVAL_COUNT} of them: the comparison can fail")

    # The posture panel: the study's third posture through the page's kernel against
    # `stiffis stiffness` (the kernel is not bit-identical in wasm: Eigen's SSE2 path natively,
    # its scalar code in the browser, docs/studio-core.md), and its rule inputs through
    # `stiffis eval` against the rule output the page shows.
    Select(by_label(driver, "Study posture")).select_by_visible_text("posture 3")
    shown = {row.find_element(By.TAG_NAME, "th").text: row.find_element(By.TAG_NAME, "td").get_attribute("data-value")
             for row in driver.find_elements(By.CSS_SELECTOR, "#posture-result tr")}
    q = driver.execute_script("return Studio.state.core.studyPostures()[2].qDeg")
    stiffness = next(csv.DictReader(io.StringIO(
        run([args.stiffis, "stiffness", "--robot", "ur5e", "--degrees"],
            input="q1,q2,q3,q4,q5,q6\n" + ",".join(repr(x) for x in q) + "\n").stdout)))
    pairs = [("stiffness along the load", "working_stiffness_n_per_mm"), ("deflection under the load", "deflection_mm"),
             ("minimum stiffness", "min_stiffness_n_per_mm"), ("condition number", "condition_number")]
    worst = max(abs(float(shown[page]) / float(stiffness[column]) - 1) for page, column in pairs)
    rule_inputs = [shown.get(f"rule input {name}") for name in names]
    answer = run([args.stiffis, "eval", rule_file], input=",".join(names) + "\n" + ",".join(rule_inputs) + "\n") \
        if None not in rule_inputs else None
    page_answer = shown.get(f"rule output {out['name']}")
    check(worst <= 1e-12 and answer is not None and  # readme-tests: studio-page 1e-12
          hex_of(float(next(csv.DictReader(io.StringIO(answer.stdout)))[out["name"]])) == hex_of(float(page_answer)),
          f"posture 3: the kernel within {worst:.1e} of stiffis stiffness (1e-12 allowed); "
          f"its rule inputs give {page_answer} in the page and in stiffis eval, to the bit")

    # 6. Slider moves: what the page redraws (rule viewer + 41x41 surface), timed in the page.
    slider = by_label(driver, "damping")
    driver.execute_script("Studio.perf.redrawMs.length = 0")
    slider.send_keys(*([Keys.ARROW_RIGHT] * SLIDER_MOVES))
    times = driver.execute_script("return Studio.perf.redrawMs.slice()")
    check(len(times) == SLIDER_MOVES, f"{len(times)} redraws for {SLIDER_MOVES} key presses on the damping slider")
    if times:
        print(f"slider move redraw (rule viewer + 41x41 surface): median {statistics.median(times):.1f} ms, "
              f"max {max(times):.1f} ms over {len(times)} moves")

    # 7. A screenshot of each panel.
    for panel in ["rules", "mf", "ruleview", "surface", "posture"]:
        element = driver.find_element(By.ID, f"panel-{panel}")
        driver.execute_script("arguments[0].scrollIntoView()", element)
        element.screenshot(os.path.join(shots, f"studio-{panel}.png"))
    print(f"screenshots: {shots}/studio-{{rules,mf,ruleview,surface,posture,diff}}.png")

    # 8. A text that does not load: the server refuses it, says why, and leaves the file alone.
    driver.find_element(By.CSS_SELECTOR, "#source-details summary").click()
    source = by_label(driver, "Rule file source")
    broken = page_text.replace("END_FUZZIFY", "END_FUZIFY", 1)
    driver.execute_script("arguments[0].value = arguments[1]; arguments[0].dispatchEvent(new Event('input'))",
                          source, broken)
    WebDriverWait(driver, 5).until(lambda d: d.find_elements(By.CSS_SELECTOR, ".diagnostic-error"))
    driver.find_element(By.ID, "save-button").click()
    WebDriverWait(driver, 10).until(lambda d: d.find_element(By.ID, "save-result").text.startswith("not saved"))
    refusal = driver.find_element(By.ID, "save-result").text
    broken_file = os.path.join(work, "broken.fcl")
    with open(broken_file, "w") as f:
        f.write(broken)
    said = re.search(r"broken\.fcl(:\d+:\d+: error: [^\n]*)", run([args.stiffis, "check", broken_file]).stdout)
    with open(rule_file) as f:
        check(f.read() == saved and refusal.startswith("not saved (HTTP 400)") and said is not None
              and said.group(1) in refusal,
              f"a bad text is refused by the server, the file unchanged; the page shows its diagnostic: {refusal[:150]}")

    # 9. A malformed file through the file input: its diagnostic at stiffis check's line:column.
    malformed = os.path.join(work, "malformed.fcl")
    with open(shipped) as f:
        text = f.read()
    with open(malformed, "w") as f:
        f.write(text.replace("stiffness IS high AND deformation IS low AND damping IS low", "stiffness IS hihg AND deformation IS low AND damping IS low", 1))
    cli_check = run([args.stiffis, "check", malformed])
    expected = re.search(r"malformed\.fcl:(\d+):(\d+): error: (.*)", cli_check.stdout + cli_check.stderr)
    driver.find_element(By.ID, "file-open").send_keys(malformed)
    WebDriverWait(driver, 5).until(lambda d: "malformed.fcl" in d.find_element(By.ID, "diagnostics").text)
    shown = driver.find_element(By.CSS_SELECTOR, "#diagnostics .diagnostic-error")
    check(cli_check.returncode == 1 and expected is not None and (shown.get_attribute("data-line"), shown.get_attribute("data-column")) == expected.groups()[:2]
          and expected.group(3) in shown.text,
          f"malformed file: page shows {shown.text.splitlines()[0]!r}; stiffis check says line {expected and expected.group(1)}, "
          f"column {expected and expected.group(2)}")

    # 10. The page's helpers (the diff the user reads before saving, the surface's contours).
    helpers = driver.execute_script(HELPER_CHECKS)
    check(helpers["diffBad"] == 0 and helpers["diffCases"] == 300,
          f"line diff: {helpers['diffCases'] - helpers['diffBad']}/{helpers['diffCases']} random edits rebuilt, minimal")
    check(helpers["contourBad"] == 0 and helpers["segments"] >= helpers["mixedCells"] > 0,
          f"contours: {helpers['segments']} segments over {helpers['mixedCells']} crossed cells, "
          f"{helpers['contourBad']} ends off their level (|error| > 1e-9)")

    # 11. Opened as a file: Chromium fetches nothing from file://, the wrapper reads the .wasm
    # from its base64 copy; load and save go through the file input and the download link.
    driver.get("file://" + os.path.abspath(os.path.join(args.web_root, "index.html")))
    try:
        WebDriverWait(driver, 15).until(lambda d: d.execute_script("return document.body.dataset.ready === 'true'")
                                        or "did not start" in d.find_element(By.ID, "status").text)
    except TimeoutException:
        pass
    status = driver.find_element(By.ID, "status").text
    if check(driver.execute_script("return document.body.dataset.ready === 'true'"), f"file:// page: the engine starts ({status})"):
        driver.find_element(By.ID, "file-open").send_keys(shipped)
        WebDriverWait(driver, 5).until(lambda d: d.find_element(By.ID, "status").text.endswith("loaded"))
        rules = driver.execute_script("return Studio.state.model && Studio.state.model.rules.length")
        link = driver.find_element(By.ID, "download-link")
        check(rules == 27 and link.get_attribute("href").startswith("blob:") and
              not driver.find_element(By.ID, "save-button").is_enabled(),
              f"file:// page: the shipped file opened through the file input ({rules} rules), saved by download")


if __name__ == "__main__":
    sys.exit(main())
