"""Look at every page of the built book in headless Chromium, at a desktop and a phone width.

For each page and width it checks that nothing is clipped (the page does not scroll sideways; a
table either fits its column or scrolls inside its own frame, and at desktop width fits), that
every figure loaded and fits, that at desktop width the status page's claims table breaks no word
across lines (a verdict read "reprodu-ced") and lets no cell's content run over the next (or
clip a formula; ``--strict-tables`` names other tables to hold to this), that the local MathJax typeset every formula, and that the page
asked nothing of the network (resources are read from the Performance API; host names are also
made unresolvable).  Usage: python .ci/browser_check.py results/book/html [--widths 1280 390] [--jobs 4].
The pages load several at a time (``--jobs``): a page's check mostly waits on the browser, not on a core.
Exit status 1 lists each problem; 2 if no Chromium is found.
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

PROBE = r"""
<script>
(function () {
  var STRICT = __STRICT__;
  function measure() {
    var out = {problems: []};
    var doc = document.scrollingElement || document.documentElement;
    if (doc.scrollWidth > window.innerWidth + 1)
      out.problems.push("the page scrolls sideways: " + doc.scrollWidth + " px > " + window.innerWidth + " px");
    var desktop = window.innerWidth >= 1000;
    document.querySelectorAll("main table").forEach(function (t, i) {
      var box = t.parentElement, r = t.getBoundingClientRect();
      var frame = getComputedStyle(box).overflowX;
      var scrolls = frame === "auto" || frame === "scroll";
      var room = box.clientWidth;
      if (t.scrollWidth > room + 1 && !scrolls)
        out.problems.push("table " + i + " is clipped: " + t.scrollWidth + " px in " + room + " px");
      if (desktop && t.scrollWidth > room + 1)
        out.problems.push("table " + i + " does not fit at desktop width: " + t.scrollWidth + " px in " + room + " px");
      if (r.right > window.innerWidth + 1 && !scrolls)
        out.problems.push("table " + i + " runs off the page");
    });
    out.strict = document.querySelectorAll(STRICT).length;
    if (desktop) document.querySelectorAll(STRICT).forEach(function (t, i) {
      // at desktop width no word of a table's text (a verdict, a statement) is broken across lines
      // (a word: letters between spaces, punctuation aside; a label or a path may break), and no
      // cell's content runs out of its cell over the next
      var walker = document.createTreeWalker(t, NodeFilter.SHOW_TEXT, null);
      var broken = [];
      while (walker.nextNode()) {
        var node = walker.currentNode;
        if (node.parentElement.closest("code, pre, mjx-container, .math")) continue;
        var re = /(^|\s)[("']?([A-Za-z]{3,})[)"'.,;:!?]*(?=\s|$)/g, m;
        while ((m = re.exec(node.data)) !== null) {
          var start = m.index + m[0].indexOf(m[2]);
          var range = document.createRange();
          range.setStart(node, start);
          range.setEnd(node, start + m[2].length);
          var lines = {};
          Array.prototype.forEach.call(range.getClientRects(), function (r) {
            if (r.width > 0) lines[Math.round(r.top)] = 1;
          });
          if (Object.keys(lines).length > 1) broken.push(m[2]);
        }
      }
      if (broken.length)
        out.problems.push(STRICT + " " + i + " breaks words across lines: " + broken.slice(0, 5).join(", "));
      var over = [];
      t.querySelectorAll("td, th").forEach(function (cell) {
        var room = cell.getBoundingClientRect();
        var wide = cell.scrollWidth > cell.clientWidth + 1;
        cell.querySelectorAll("*").forEach(function (e) {  // a formula clipped by its own frame, or past the cell
          if (e.closest("mjx-assistive-mml")) return;  // MathJax's copy for screen readers, hidden by design
          var r = e.getBoundingClientRect();
          var clips = getComputedStyle(e).overflowX !== "visible";
          if (clips && e.clientWidth > 0 && e.scrollWidth > e.clientWidth + 4) wide = true;
          if (r.width > 0 && r.right > room.right + 1) wide = true;
        });
        if (wide) over.push(cell.textContent.trim().slice(0, 30));
      });
      if (over.length)
        out.problems.push(STRICT + " " + i + ": " + over.length + " cells run out of their cell: " +
                          over.slice(0, 3).join("; "));
    });
    document.querySelectorAll("main img").forEach(function (im) {
      if (!im.complete || im.naturalWidth === 0) out.problems.push("figure not loaded: " + im.getAttribute("src"));
      var room = im.parentElement.getBoundingClientRect().width;
      if (im.getBoundingClientRect().width > room + 1) out.problems.push("figure wider than its column: " + im.getAttribute("src"));
    });
    var pending = document.querySelectorAll("main .math:not(:has(mjx-container))").length;
    if (pending) out.problems.push(pending + " formulas not typeset by MathJax");
    out.formulas = document.querySelectorAll("mjx-container").length;
    out.network = performance.getEntriesByType("resource").map(function (e) { return e.name; })
      .filter(function (n) { return /^https?:/.test(n); });
    out.network.forEach(function (n) { out.problems.push("network request: " + n); });
    var pre = document.createElement("pre");
    pre.id = "replicate-browser-check";
    pre.textContent = JSON.stringify(out);
    document.body.appendChild(pre);
  }
  function ready() {
    if (window.MathJax && MathJax.startup && MathJax.startup.promise) MathJax.startup.promise.then(measure);
    else measure();
  }
  window.addEventListener("load", function () { setTimeout(ready, 200); });
})();
</script>
"""


def chromium() -> str | None:
    for name in ("chromium-headless-shell", "chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


STRICT_TABLES = "main table.status-claims"  # the tables whose words and cells the check reads at desktop width


def check_page(browser: str, page: Path, width: int, strict: str = STRICT_TABLES) -> tuple[list[str], int]:
    """The problems of ``page`` at ``width`` px, and how many tables ``strict`` selected there."""
    probe = page.with_name(f".{page.stem}.browser-check-{width}.html")
    script = PROBE.replace("__STRICT__", json.dumps(strict))
    probe.write_text(page.read_text(encoding="utf-8").replace("</body>", script + "</body>"), encoding="utf-8")
    try:
        with tempfile.TemporaryDirectory() as profile:
            proc = subprocess.run(
                [browser, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--host-resolver-rules=MAP * ~NOTFOUND", f"--user-data-dir={profile}",
                 f"--window-size={width},900", "--virtual-time-budget=15000", "--dump-dom", probe.as_uri()],
                capture_output=True, text=True, timeout=120, check=False,
            )
    finally:
        probe.unlink()
    m = re.search(r"<pre id=\"replicate-browser-check\"[^>]*>(.*?)</pre>", proc.stdout, re.S)
    if not m:
        return [f"the probe did not report (exit {proc.returncode}): {proc.stderr[-300:]}"], 0
    data = json.loads(m.group(1).replace("&amp;", "&").replace("&lt;", "<").replace("&gt;", ">"))
    return data["problems"], data.get("strict", 0)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("html", type=Path)
    ap.add_argument("--widths", type=int, nargs="+", default=[1280, 390])
    ap.add_argument("--strict-tables", default=STRICT_TABLES,
                    help="CSS selector of the tables whose words must not break and whose cells must hold their "
                         f"content at desktop width (default {STRICT_TABLES!r}; 'main table' reads every table)")
    ap.add_argument("--jobs", type=int, default=4, help="pages loaded at once (default 4)")
    a = ap.parse_args(argv)
    browser = chromium()
    if browser is None:
        print("no Chromium found: the browser check was not run")
        return 2
    pages = sorted(
        p.resolve()
        for p in a.html.glob("*.html")
        if p.name not in ("genindex.html", "search.html") and "</body>" in p.read_text(encoding="utf-8")
    )  # index.html only redirects
    views = [(page, width) for page in pages for width in a.widths]
    with ThreadPoolExecutor(max(1, a.jobs)) as pool:
        results = pool.map(lambda view: check_page(browser, *view, a.strict_tables), views)
        bad = strict_seen = 0
        for (page, width), (problems, strict) in zip(views, results, strict=True):
            bad += len(problems)
            strict_seen += strict
            print(f"{'ok  ' if not problems else 'FAIL'} {page.name} at {width} px", flush=True)
            for p in problems:
                print(f"     {p}")
    if not strict_seen:
        bad += 1
        print(f"FAIL no page holds a table {a.strict_tables!r}: the check of its words and cells read nothing")
    print(f"{len(pages)} pages at {a.widths} px: {bad} problems")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
