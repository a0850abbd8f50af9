#!/usr/bin/python3
"""Opens a hoikit report page in headless Chromium and checks what it rendered.

Usage: cli_report_browser.py PAGE.html OUT_DIR [EXPECTED_CAMERAS] [--charts ID,...]
                             [--shots ID,...] [--hands] [--meshes] [--full-page]
                             [--and PAGE.html OUT_DIR ...]

--and: more pages, each with its own options, opened one after the other in the same
browser and the same tab (the browser's start and a tab's first page are most of the
run time on a loaded machine).
--charts: these charts (data-chart ids) must be on the page (and, with the self-check
ok, drawn); a wanted chart that is a value heat map (it has data-max, e.g. the
projection's 1-sigma) must also fill its cells with at least 3 different colours;
--shots: save a screenshot of each of these charts as OUT_DIR/ID.png; --hands /
--meshes: the 3D view must draw hand bones / mesh triangles at its first step.

Drives Chromium over --remote-debugging-pipe (the DevTools protocol, no network
port): loads the page, waits for its self-check (#selfcheck, web/report/report.js),
fails on any console error or uncaught exception, saves OUT_DIR/report.png (the top of
the page, the 1280 x 900 window; the whole page with --full-page, which costs 1-4 s
per page on a loaded machine) and OUT_DIR/scene.png (the 3D view), and prints one line
per page
"report page NAME: ok (...)". Exit 77 when chromium is not installed. The browser gets a
private profile in OUT_DIR and is killed (its process group) at the end.
"""
import base64
import json
import os
import select
import shutil
import signal
import subprocess
import sys
import time

TIMEOUT_S = 30.0


class Browser:
    def __init__(self, executable, profile):
        to_browser_r, self.to_browser = os.pipe()
        self.from_browser, from_browser_w = os.pipe()

        def fds():  # the pipe's ends as the browser expects them: 3 in, 4 out
            os.dup2(to_browser_r, 3)
            os.dup2(from_browser_w, 4)

        self.proc = subprocess.Popen(
            [executable, "--headless=new", "--no-sandbox", "--remote-debugging-pipe",
             "--user-data-dir=" + profile, "--enable-unsafe-swiftshader",
             "--no-first-run", "--disable-extensions", "--window-size=1280,900",
             "about:blank"],
            pass_fds=(3, 4), preexec_fn=fds, start_new_session=True,
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self.buffer = b""
        self.next_id = 0
        self.events = []

    def _read_message(self):
        while b"\0" not in self.buffer:
            ready, _, _ = select.select([self.from_browser], [], [], TIMEOUT_S)
            if not ready:
                raise RuntimeError("the browser did not answer in %.0f s" % TIMEOUT_S)
            chunk = os.read(self.from_browser, 1 << 16)
            if not chunk:
                raise RuntimeError("the browser closed its pipe")
            self.buffer += chunk
        text, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(text)

    def call(self, method, params=None, session=None):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self.to_browser, json.dumps(message).encode() + b"\0")
        while True:
            reply = self._read_message()
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError(method + ": " + json.dumps(reply["error"]))
                return reply.get("result", {})
            self.events.append(reply)

    def kill(self):
        try:
            os.killpg(self.proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        self.proc.wait()


def console_errors(events):
    errors = []
    for e in events:
        method, params = e.get("method"), e.get("params", {})
        if method == "Runtime.exceptionThrown":
            errors.append("exception: " + json.dumps(params["exceptionDetails"])[:300])
        elif method == "Runtime.consoleAPICalled" and params.get("type") == "error":
            errors.append("console.error: " + json.dumps(params.get("args"))[:300])
        elif method == "Log.entryAdded" and params["entry"].get("level") == "error":
            errors.append("log: " + params["entry"].get("text", ""))
    return errors


def parse_job(args):
    """PAGE OUT_DIR [CAMERAS] [--charts ID,...] [--hands] [--meshes]"""
    want_hands, want_meshes = "--hands" in args, "--meshes" in args
    full_page = "--full-page" in args
    lists = {}
    for flag in ("--charts", "--shots"):
        lists[flag] = []
        if flag in args:
            at = args.index(flag)
            lists[flag] = args[at + 1].split(",")
            args = args[:at] + args[at + 2:]
    args = [a for a in args if a not in ("--hands", "--meshes", "--full-page")]
    return {"page": os.path.abspath(args[0]), "out_dir": args[1],
            "cameras": int(args[2]) if len(args) > 2 else None,
            "charts": lists["--charts"], "shots": lists["--shots"], "hands": want_hands,
            "meshes": want_meshes, "full_page": full_page}


# Per value heat map (an svg.chart with data-max): the distinct fills of its cells.
HEATMAP_FILLS_JS = (
    "(function(){var out={};document.querySelectorAll('svg.chart[data-max]')"
    ".forEach(function(s){var f={};s.querySelectorAll('.mark').forEach(function(m){"
    "f[getComputedStyle(m).fill]=1;});out[s.dataset.chart]=Object.keys(f).length;});"
    "return out;})()")


def save_chart_shot(browser, session, chart, path):
    """A screenshot of one chart (its <figure>); False when it is not on the page."""
    rect = evaluate(browser, session,
                    "(function(){var s=document.querySelector('svg.chart[data-chart=\"%s\"]');"
                    "if(!s)return null;s.scrollIntoView();var r=s.getBoundingClientRect();"
                    "return {x:r.x+scrollX,y:r.y+scrollY,width:r.width,height:r.height};})()"
                    % chart)
    if not rect:
        return False
    shot = browser.call("Page.captureScreenshot", {
        "format": "png", "captureBeyondViewport": True, "clip": dict(rect, scale=1)},
        session=session)
    with open(path, "wb") as f:
        f.write(base64.b64decode(shot["data"]))
    return True


def evaluate(browser, session, expression):
    return browser.call("Runtime.evaluate", {"expression": expression, "returnByValue": True},
                        session=session)["result"].get("value")


def attach_tab(browser):
    """The tab the browser opened with (a new one if it has none), attached."""
    pages = [t for t in browser.call("Target.getTargets")["targetInfos"]
             if t["type"] == "page"]
    target = (pages[0]["targetId"] if pages else
              browser.call("Target.createTarget", {"url": "about:blank"})["targetId"])
    session = browser.call("Target.attachToTarget",
                           {"targetId": target, "flatten": True})["sessionId"]
    for domain in ("Runtime.enable", "Log.enable", "Page.enable"):
        browser.call(domain, session=session)
    return session


def open_page(browser, session, job):
    """Opens one page in the tab; returns (failures, summary line)."""
    os.makedirs(job["out_dir"], exist_ok=True)
    browser.events = []
    url = "file://" + job["page"]
    start = time.monotonic()
    browser.call("Page.navigate", {"url": url}, session=session)
    status = "pending"
    while status == "pending" and time.monotonic() - start < TIMEOUT_S:
        time.sleep(0.1)
        # This page's document, not the one before it in the tab.
        status = evaluate(browser, session,
                          "location.href === %s && document.readyState === 'complete' && "
                          "document.getElementById('selfcheck').dataset.status"
                          % json.dumps(url)) or "pending"
    opened_s = time.monotonic() - start
    # The page's own share: navigation start to the end of its load event (the
    # self-check runs in it), without the tab's and the protocol's overhead.
    load_ms = evaluate(browser, session,
                       "performance.getEntriesByType('navigation')[0].loadEventEnd") or 0
    check = json.loads(evaluate(browser, session,
                                "JSON.stringify(Object.assign({text: document.getElementById("
                                "'selfcheck').textContent}, document.getElementById("
                                "'selfcheck').dataset))"))
    charts_on_page = evaluate(browser, session,
                              "Array.from(document.querySelectorAll('svg.chart'))"
                              ".map(function(s){return s.dataset.chart;})")
    heatmap_fills = evaluate(browser, session, HEATMAP_FILLS_JS) or {}
    shot = browser.call("Page.captureScreenshot",
                        {"format": "png", "captureBeyondViewport": job["full_page"]},
                        session=session)
    with open(os.path.join(job["out_dir"], "report.png"), "wb") as f:
        f.write(base64.b64decode(shot["data"]))
    rect = evaluate(browser, session,
                    "(function(){var c=document.getElementById('scene-canvas');"
                    "if(!c)return null;c.scrollIntoView();var r=c.getBoundingClientRect();"
                    "return {x:r.x+scrollX,y:r.y+scrollY,width:r.width,height:r.height};})()")
    if rect:
        shot = browser.call("Page.captureScreenshot", {
            "format": "png", "captureBeyondViewport": True,
            "clip": dict(rect, scale=1)}, session=session)
        with open(os.path.join(job["out_dir"], "scene.png"), "wb") as f:
            f.write(base64.b64decode(shot["data"]))
    failures = []
    for chart in job["shots"]:
        if not save_chart_shot(browser, session, chart,
                               os.path.join(job["out_dir"], chart + ".png")):
            failures.append("no chart %s to take a screenshot of" % chart)
    failures += console_errors(browser.events)
    if check.get("status") != "ok":
        failures.append("self-check: " + check.get("text", status))
    cameras = job["cameras"]
    if cameras is not None and check.get("cameras") != str(cameras):
        failures.append("3D view shows %s cameras, expected %d" % (check.get("cameras"), cameras))
    for chart in job["charts"]:
        if chart not in charts_on_page:
            failures.append("chart %s is not on the page" % chart)
        elif chart in heatmap_fills and heatmap_fills[chart] < 3:
            failures.append("heat map %s has %d colours" % (chart, heatmap_fills[chart]))
    if job["hands"] and int(check.get("handBones", "0")) == 0:
        failures.append("the 3D view drew no hand bones")
    if job["meshes"] and int(check.get("handTriangles", "0")) == 0:
        failures.append("the 3D view drew no hand mesh")
    drawn, total = check.get("charts", "0/0").split("/")
    if drawn != total or int(total) == 0:
        failures.append("charts drawn: " + check.get("charts", "none"))
    line = ("report page %s: ok (%s charts, %s cameras, %s lit pixels, %s hand bones, "
            "%s hand triangles, opened in %.1f s, load event at %.2f s)" %
            (os.path.join(*job["page"].split(os.sep)[-2:]), check.get("charts"), check.get("cameras"),
             check.get("pixels"), check.get("handBones", "0"),
             check.get("handTriangles", "0"), opened_s, load_ms / 1000.0))
    return failures, line


def main():
    args, jobs = sys.argv[1:], []
    while "--and" in args:
        jobs.append(parse_job(args[:args.index("--and")]))
        args = args[args.index("--and") + 1:]
    jobs.append(parse_job(args))
    executable = shutil.which("chromium") or shutil.which("chromium-browser")
    if executable is None:
        print("skipped: chromium not found")
        return 77
    os.makedirs(jobs[0]["out_dir"], exist_ok=True)
    browser = Browser(executable, os.path.join(jobs[0]["out_dir"], "chromium-profile"))
    failed = False
    try:
        session = attach_tab(browser)
        for job in jobs:
            failures, line = open_page(browser, session, job)
            if failures:
                print("FAIL %s: %s" % (job["page"], "; ".join(failures)))
                failed = True
            else:
                print(line)
    finally:
        browser.kill()
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
