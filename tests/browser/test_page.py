#!/usr/bin/python3
"""The page of `holdfast serve` in headless Chromium (ctest label `browser`).

Starts `holdfast serve --port 0`, reads its first line for the address, then: loads searches from
the URL and compares #q1 and #elements with the command line's text output; clicks a set and
compares its Q1 with `holdfast evaluate`; refuses URLs naming an unknown model, setting or value
(one error line, the URL kept, nothing run); colours by distance, sampling order and contribution;
cancels a long search from the keyboard (Esc) and checks the best set is kept; opens the compare
and run-log tabs; and fails on any error in the browser's console. Screenshots go to --output.

Exits 77 (ctest's SKIP_RETURN_CODE) with a message where Chromium, chromedriver or selenium is
missing.
"""
import argparse
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

SKIP = 77
HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
DATASETS = os.path.join(SOURCE, "datasets")
REPORTS = os.path.join(SOURCE, "reports")


def skip(message):
    print(f"SKIP: {message}")
    sys.exit(SKIP)


try:
    from selenium import webdriver
    from selenium.common.exceptions import TimeoutException
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys
    from selenium.webdriver.support.ui import Select, WebDriverWait
except ImportError:
    skip("python3-selenium is not installed (apt-get install chromium chromium-driver python3-selenium)")


def find_program(names):
    for name in names:
        path = shutil.which(name) or (f"/usr/bin/{name}" if os.path.exists(f"/usr/bin/{name}") else None)
        if path:
            return path
    return None


class Failures:
    def __init__(self):
        self.items = []

    def check(self, condition, message):
        if condition:
            print(f"ok: {message}")
        else:
            print(f"FAIL: {message}")
            self.items.append(message)


def cli_text(holdfast, args):
    """The command line's text output, and the value after each label ("Q1", "elements")."""
    out = subprocess.run([holdfast] + args, check=True, capture_output=True, text=True).stdout
    fields = {}
    for line in out.splitlines():
        match = re.match(r"^(\S+(?: \S+)?)\s{2,}(.*)$", line)
        if match and match.group(1) not in fields:
            fields[match.group(1)] = match.group(2).strip()
    return fields


def interrupted_run_log(folder):
    """A copy of the paper's run log cut after 13 of its 252 runs, as an interrupted sweep leaves it."""
    log = os.path.join(folder, "interrupted-run")
    os.makedirs(log, exist_ok=True)
    source = os.path.join(REPORTS, "paper-run")
    with open(os.path.join(source, "experiment.json")) as f:
        experiment = json.load(f)
    experiment.update(status="interrupted", rows=13)
    with open(os.path.join(log, "experiment.json"), "w") as f:
        json.dump(experiment, f)
    with open(os.path.join(source, "runs.jsonl")) as f, open(os.path.join(log, "runs.jsonl"), "w") as out:
        out.writelines(f.readlines()[:13])
    return folder


def start_server(holdfast, runs_folder):
    process = subprocess.Popen([holdfast, "serve", "--port", "0", "--runs", REPORTS, "--runs", runs_folder],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = process.stdout.readline().strip()
    match = re.fullmatch(r"serving (http://127\.0\.0\.1:\d+/)", line)
    if not match:
        process.kill()
        raise SystemExit(f"FAIL: the first line of holdfast serve is {line!r}; stderr: {process.stderr.read()}")
    return process, match.group(1)


def make_driver():
    chromium = find_program(["chromium", "chromium-browser", "google-chrome"])
    driver_path = find_program(["chromedriver"])
    if not chromium or not driver_path:
        skip("chromium or chromedriver is not installed (apt-get install chromium chromium-driver)")
    options = webdriver.ChromeOptions()
    options.binary_location = chromium
    for flag in ["--headless=new", "--no-sandbox", "--window-size=1280,800", "--use-angle=swiftshader",
                 "--enable-unsafe-swiftshader", "--disable-dev-shm-usage"]:
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    try:
        from selenium.webdriver.chrome.service import Service
        return webdriver.Chrome(service=Service(driver_path), options=options)
    except Exception as error:  # a browser that does not start here is a missing prerequisite
        skip(f"chromium did not start: {error}")


def text_of(driver, element_id):
    return driver.find_element(By.ID, element_id).text.strip()


def wait_text(driver, element_id, seconds, unwanted=("–", "", "none")):
    WebDriverWait(driver, seconds).until(lambda d: text_of(d, element_id) not in unwanted)
    return text_of(driver, element_id)


def console_errors(driver, seen):
    entries = driver.get_log("browser")
    seen.extend(entries)
    return [e for e in entries if e.get("level") == "SEVERE"]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--holdfast", required=True)
    parser.add_argument("--output", required=True)
    args = parser.parse_args()
    os.makedirs(args.output, exist_ok=True)
    stale = os.path.join(args.output, "failure.png")
    if os.path.exists(stale):
        os.remove(stale)  # from an earlier run: only this run's failure is shown
    failures = Failures()
    driver = make_driver()
    server, url = start_server(args.holdfast, interrupted_run_log(os.path.join(args.output, "run-logs")))
    log = []
    errors = []
    try:
        shot = lambda name: driver.save_screenshot(os.path.join(args.output, name))

        # 1. The square, from the URL: the four midpoints at mu 0.5.
        driver.get(url + "?model=square.xy&points=4&mu=0.5&solver=swap&run=1")
        q1 = wait_text(driver, "q1", 60)
        expected = cli_text(args.holdfast, ["search", os.path.join(DATASETS, "square.xy"), "--points", "4",
                                            "--mu", "0.5", "--solver", "swap", "--quiet"])
        failures.check(q1 == expected["Q1"], f"square: #q1 {q1!r} is the command line's {expected['Q1']!r}")
        failures.check(text_of(driver, "elements") == expected["elements"],
                       f"square: #elements {text_of(driver, 'elements')!r} is {expected['elements']!r}")
        # A run of milliseconds draws one flat line: its value axis is fitted to Q1, not -5..5.
        axis = driver.execute_script("return [state.progressChart.scales.y.min, state.progressChart.scales.y.max];")
        failures.check(axis[0] < float(q1) < axis[1] and axis[1] - axis[0] < float(q1),
                       f"square: the progress chart's value axis {axis} is fitted to Q1 {q1}")
        # The picture download posts the result's contacts: the server draws the command line's SVG.
        picture = driver.execute_async_script(
            "const done = arguments[arguments.length - 1];"
            "fetch('/api/picture', {method: 'POST', headers: {'Content-Type': 'application/json'},"
            " body: JSON.stringify(pictureBody(state.result))})"
            ".then(async (r) => done([r.status, await r.text()])).catch((e) => done([0, String(e)]));")
        failures.check(picture[0] == 200 and "<svg" in picture[1] and "Q1" in picture[1],
                       f"square: the picture download answers an SVG (status {picture[0]}: {picture[1][:120]!r})")
        # Click the four segments: the set's Q1 is evaluate's.
        for index in range(4):  # found again each time: the view may be redrawn between clicks
            line = driver.find_elements(By.CSS_SELECTOR, "#view svg line")[index]
            ActionChains(driver).move_to_element(line).click().perform()
            time.sleep(0.2)
        set_q1 = wait_text(driver, "set-q1", 30)
        ids = text_of(driver, "set-elements").split()
        evaluated = cli_text(args.holdfast, ["evaluate", os.path.join(DATASETS, "square.xy"), "--elements",
                                             ",".join(ids), "--mu", "0.5"])
        WebDriverWait(driver, 30).until(lambda d: text_of(d, "set-q1") == evaluated["Q1"])
        failures.check(text_of(driver, "set-q1") == evaluated["Q1"],
                       f"square: the clicked set {ids} has Q1 {text_of(driver, 'set-q1')!r} = evaluate's {evaluated['Q1']!r}")
        shot("square.png")
        errors += console_errors(driver, log)

        # 1b. A URL the server refuses (an unknown model, setting or value) runs nothing: one error
        # line, shown in full, names what is wrong, and the URL stays as given.
        refused = [
            ("?model=sqare.xy&points=4&mu=0.5&run=1", "unknown model 'sqare.xy' (the server has: "),
            ("?model=../../etc/passwd&points=4&run=1", "unknown model '../../etc/passwd'"),
            ("?model=square.xy&points=4&mu=0.5&max-visits=10&run=1", "--max-visits "),
            ("?model=square.xy&points=4&solver=nosuch&run=1", "unknown solver 'nosuch'"),
            ("?model=square.xy&points=4&mu=abc&run=1", "--mu"),
            ("?model=square.xy&points=4&cone-edges=8&run=1", "--cone-edges applies to 3D models only"),
        ]
        for query, words in refused:
            driver.get(url + query)
            WebDriverWait(driver, 30).until(lambda d: d.execute_script("return !!state.view") and text_of(d, "error"))
            said = text_of(driver, "error")
            failures.check(words in said, f"refused {query}: the error line {said[:90]!r}... says {words!r}")
            shown = driver.execute_script("const e = $('error'); return [e.scrollWidth <= e.clientWidth, e.offsetHeight];")
            failures.check(shown[0] and shown[1] > 0, f"refused {query}: the error line is shown in full {shown}")
            failures.check(driver.current_url == url + query, f"refused {query}: the URL stays {driver.current_url!r}")
            time.sleep(0.3)  # a search would have started by now
            failures.check(driver.execute_script("return state.job === null && state.result === null")
                           and text_of(driver, "q1") == "–", f"refused {query}: nothing ran")
            if query.startswith("?model=sqare"):
                shot("refused-model.png")
        # A contour's cones have 2 edges: its form has no cone-edges field; a mesh's has.
        failures.check(driver.execute_script("return findField('cone-edges') === undefined && state.view.dimension === 2"),
                       "square: the form shows no cone-edges")
        # A flag the form has as a checkbox is named by its label; noise in a legend bound reads 0.
        for message, expected_words in [
                ("open: --allow-open takes it; --mu 0.5", 'open: the "allow-open" checkbox takes it; --mu 0.5'),
                ("--flip-normals does not apply to --allow-open false: give --allow-open",
                 'the "flip-normals" checkbox does not apply to the "allow-open" checkbox unticked: tick the "allow-open" checkbox'),
                ("(its settings: --starts, --prune, --init)", "(its settings: --starts, --prune, --init)")]:
            words = driver.execute_script("return inPageWords(arguments[0]);", message)
            failures.check(words == expected_words, f"a checkbox is named by its label: {words!r}")
        bounds = driver.execute_script("return [legendBound(-1.38778e-17, -1.38778e-17, 0.2), legendBound(0.2, -1.38778e-17, 0.2)];")
        failures.check(bounds == ["0", "0.2"], f"legend bounds {bounds} read 0 and 0.2")
        errors += console_errors(driver, log)

        # 2. The pawn, 7 points at mu 0.1, 300 visits: the README's main job.
        driver.get(url + "?model=pawn-1248.off&points=7&mu=0.1&solver=swap&max-visited=300&run=1")
        q1 = wait_text(driver, "q1", 180)
        failures.check(driver.execute_script("return findField('cone-edges') !== undefined"), "pawn: the form shows cone-edges")
        expected = cli_text(args.holdfast, ["search", os.path.join(DATASETS, "pawn-1248.off"), "--points", "7",
                                            "--mu", "0.1", "--solver", "swap", "--max-visited", "300", "--quiet"])
        failures.check(q1 == expected["Q1"], f"pawn: #q1 {q1!r} is the command line's {expected['Q1']!r}")
        failures.check(text_of(driver, "elements") == expected["elements"],
                       f"pawn: #elements {text_of(driver, 'elements')!r} is {expected['elements']!r}")
        # The best-Q1 chart ends at the result's Q1, however short the run was against the polls.
        chart = driver.execute_script(
            "return state.progressChart.data.datasets[0].data.map((p) => [p.x, p.y]);")
        failures.check(len(chart) >= 2 and all(b[0] >= a[0] and b[1] >= a[1] for a, b in zip(chart, chart[1:]))
                       and f"{chart[-1][1]:.10g}" == expected["Q1"],
                       f"pawn: the progress chart rises to Q1 {expected['Q1']}: {chart[-3:]}")
        time.sleep(0.5)
        shot("pawn.png")
        # Click triangles on the mesh (clicks, not drags): the set's Q1 is evaluate's.
        canvas = driver.find_element(By.CSS_SELECTOR, "#view canvas")
        width, height = canvas.size["width"], canvas.size["height"]
        for dx, dy in [(0, -0.25), (0, 0.05), (0.04, 0.3), (-0.05, -0.1)]:
            ActionChains(driver).move_to_element_with_offset(canvas, int(dx * width), int(dy * height)).click().perform()
            time.sleep(0.2)
        ids = [i for i in text_of(driver, "set-elements").split() if i != "none"]
        failures.check(len(ids) >= 2, f"pawn: clicking the mesh picked elements {ids}")
        if ids:
            evaluated = cli_text(args.holdfast, ["evaluate", os.path.join(DATASETS, "pawn-1248.off"), "--elements",
                                                 ",".join(ids), "--mu", "0.1"])
            try:
                WebDriverWait(driver, 30).until(lambda d: text_of(d, "set-q1") == evaluated["Q1"])
            except TimeoutException:
                pass
            failures.check(text_of(driver, "set-q1") == evaluated["Q1"],
                           f"pawn: the clicked set has Q1 {text_of(driver, 'set-q1')!r} = evaluate's {evaluated['Q1']!r}")
        # The search's own set, taken as the user's: evaluate gives the search's Q1.
        driver.find_element(By.ID, "set-from-result").click()
        WebDriverWait(driver, 30).until(lambda d: text_of(d, "set-q1") == text_of(d, "q1"))
        failures.check(text_of(driver, "set-q1") == expected["Q1"],
                       f"pawn: the result's set evaluated again: {text_of(driver, 'set-q1')!r}")
        for mode in ["distance", "sampling", "contribution"]:
            Select(driver.find_element(By.ID, "colour")).select_by_value(mode)
            WebDriverWait(driver, 60).until(lambda d: d.find_element(By.ID, "legend").text.strip() != "")
            time.sleep(0.3)
            shot(f"pawn-{mode}.png")
            failures.check(True, f"pawn: coloured by {mode}")
        errors += console_errors(driver, log)

        # 2b. The bare address opens the README's main job, filled in: Run (the r key) shows its result.
        driver.get(url)
        WebDriverWait(driver, 60).until(lambda d: d.execute_script("return !!state.view && !!$('run') && !$('run').disabled"))
        driver.find_element(By.TAG_NAME, "body").send_keys("r")
        q1 = wait_text(driver, "q1", 180)
        failures.check(q1 == expected["Q1"] and text_of(driver, "elements") == expected["elements"],
                       f"bare address, Run: {q1!r} {text_of(driver, 'elements')!r} is the main job's {expected['Q1']!r}")
        errors += console_errors(driver, log)

        # 3. A 20,000-triangle mesh (the pawn refined twice): contacts still drawn and visible.
        driver.get(url + "?model=pawn-1248.off&refine=2&points=7&mu=0.1&solver=swap&max-visited=300&run=1")
        q1 = wait_text(driver, "q1", 300)
        expected = cli_text(args.holdfast, ["search", os.path.join(DATASETS, "pawn-1248.off"), "--refine", "2",
                                            "--points", "7", "--mu", "0.1", "--solver", "swap", "--max-visited", "300",
                                            "--quiet"])
        failures.check(q1 == expected["Q1"], f"pawn refined twice (19968 triangles): #q1 {q1!r} is {expected['Q1']!r}")
        time.sleep(0.5)
        shot("pawn-20k.png")
        errors += console_errors(driver, log)

        # 4. A long search, cancelled from the keyboard: the best set so far is kept.
        driver.get(url + "?model=pawn-1248.off&points=7&mu=0.1&solver=anneal&max-evaluations=50000000&run=1")
        WebDriverWait(driver, 60).until(lambda d: "best" in text_of(d, "progress-text"))
        time.sleep(1.5)
        shot("cancel-running.png")
        driver.find_element(By.TAG_NAME, "body").send_keys(Keys.ESCAPE)
        status = wait_text(driver, "result-status", 60)
        failures.check(status == "cancelled", f"anneal cancelled with Esc: status {status!r}")
        failures.check(len(text_of(driver, "elements").split()) == 7, f"the best set so far is kept: {text_of(driver, 'elements')!r}")
        shot("cancelled.png")

        # 5. The session's results side by side, and a run log.
        driver.find_element(By.CSS_SELECTOR, ".tab[data-tab=compare]").click()
        time.sleep(0.5)
        rows = driver.find_elements(By.CSS_SELECTOR, "#compare-table tr")
        failures.check(len(rows) >= 2, f"compare: {len(rows) - 1} results in the table")
        shot("compare.png")
        driver.find_element(By.CSS_SELECTOR, ".tab[data-tab=runs]").click()
        try:
            WebDriverWait(driver, 60).until(lambda d: "runs shown" in text_of(d, "run-count"))
            failures.check(True, f"run log: {text_of(driver, 'run-count')}")
            Select(driver.find_element(By.ID, "run-log")).select_by_value("paper-run")
            WebDriverWait(driver, 60).until(lambda d: "shown of 252" in text_of(d, "run-count"))
            failures.check("planned" not in text_of(driver, "run-count"), f"a finished run log: {text_of(driver, 'run-count')}")
            Select(driver.find_element(By.ID, "run-log")).select_by_value("interrupted-run")
            WebDriverWait(driver, 60).until(lambda d: "shown of 13" in text_of(d, "run-count"))
            failures.check("interrupted: 13 of 252 planned runs" in text_of(driver, "run-count") and
                           "--resume" in text_of(driver, "run-count"),
                           f"an interrupted run log says so: {text_of(driver, 'run-count')}")
            Select(driver.find_element(By.ID, "run-log")).select_by_value("paper-run")
            WebDriverWait(driver, 60).until(lambda d: "shown of 252" in text_of(d, "run-count"))
            time.sleep(0.5)
        except TimeoutException:
            failures.check(False, "run log: the charts appeared")
        shot("runs.png")
        errors += console_errors(driver, log)
        failures.check(not errors, "no errors in the browser's console" +
                       ("" if not errors else ": " + "; ".join(e["message"] for e in errors)))
    except Exception:
        # What the page showed and said when it went wrong.
        driver.save_screenshot(os.path.join(args.output, "failure.png"))
        for entry in log + driver.get_log("browser"):
            print(f"console: {entry.get('level')} {entry.get('message')}")
        for element_id in ["status", "error", "set-elements", "set-q1", "set-error", "q1", "progress-text"]:
            try:
                print(f"#{element_id}: {text_of(driver, element_id)!r}")
            except Exception:
                pass
        raise
    finally:
        driver.quit()
        server.send_signal(signal.SIGTERM)
        try:
            status = server.wait(timeout=30)
        except subprocess.TimeoutExpired:
            server.kill()
            status = None
        failures.check(status == 128 + signal.SIGTERM, f"holdfast serve stopped on SIGTERM with status {status}")
    print(f"screenshots in {args.output}")
    if failures.items:
        print(f"{len(failures.items)} failed")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
