#!/usr/bin/python3
"""The printed HTML page of `inertc --html`: no table row cut, by Chromium's own print.

Usage: check_html_print.py INERTC DATA_DIR WORK_DIR

Makes the page of data/arizona.dat and prints a copy of it to PDF twice, on letter by
`chromium --print-to-pdf` and on A4 by the DevTools protocol's Page.printToPDF (cdp_pipe.py),
then reads each PDF's text per page with poppler's pdftotext. The copy is the page with a
script added that marks every cell of every table: a token "#R<k>#" at its top and
"#E<k>#" at its bottom (k the row's number in the page), and "#H<t>#" in every heading of table t,
each in 1 px type and out of the flow (absolutely placed in the cell's top left and bottom
right corners), so that the marks leave the layout they check as it is. Then:
 - no row is cut between two pages: all the tokens of row k are on one page (a cell whose
   lines are split puts its #R and #E on two pages);
 - every cell is printed whole: each row has its cells' count of #R and of #E tokens, so no
   column runs past the paper's edge and no collapsed (<details>) table is left out;
 - a table carried over to the next page repeats its heading there: every page holding a row
   of table t holds #H<t>.

Exit 77 (CTest's skip) with a message when no Chromium, no html5lib or no pdftotext is
installed: Debian `chromium`, `python3-html5lib` and `poppler-utils`, test dependencies in
cmake/debian-packages-test.txt.
"""

import collections
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_html_page as browser_page  # noqa: E402  (skips without Chromium or html5lib)
import cdp_pipe  # noqa: E402
import html5lib  # noqa: E402

check = browser_page.check

PDFTOTEXT = shutil.which("pdftotext")
if not PDFTOTEXT:
    browser_page.skip("pdftotext is not installed (apt-get install poppler-utils), so the "
                      "printed page is not read back")

# Marks every cell and heading (see above); the page's own script is left as it is.
MARK = """<script>
(function () {
  "use strict";
  // Out of the flow, so that the marks take no room and the layout is the page's own: in the
  // top left corner of the cell and in its bottom right corner.
  function mark(cell, text, corner) {
    var span = document.createElement("span");
    span.style.cssText = "position: absolute; font-size: 1px; line-height: 1px; " +
                         "white-space: nowrap; " + corner;
    span.textContent = text;
    cell.style.position = "relative";
    cell.appendChild(span);
  }
  var k = 0;
  document.querySelectorAll("table").forEach(function (table, t) {
    table.querySelectorAll("thead th").forEach(function (th) {
      mark(th, "#H" + t + "#", "left: 0; top: 0");
    });
    table.querySelectorAll("tbody > tr").forEach(function (tr) {
      Array.prototype.forEach.call(tr.cells, function (cell) {
        mark(cell, "#R" + k + "#", "left: 0; top: 0");
        mark(cell, "#E" + k + "#", "right: 0; bottom: 0");
      });
      ++k;
    });
  });
})();
</script>
"""


def rows_of(page):
    """(table number, cells) of every body row of the page, in the order the script numbers
    them."""
    tree = html5lib.parse(open(page, "rb").read(), namespaceHTMLElements=False)
    rows = []
    for t, table in enumerate(tree.iter("table")):
        for body in table.findall("tbody"):
            for tr in body.findall("tr"):
                rows.append((t, len([c for c in tr if c.tag in ("td", "th")])))
    return rows


def check_pdf(label, pdf, rows):
    text = subprocess.run([PDFTOTEXT, "-enc", "UTF-8", pdf, "-"], check=True,
                          capture_output=True).stdout.decode("utf-8", "replace")
    pages = text.split("\f")
    if pages and not pages[-1].strip():
        pages.pop()
    on_pages = collections.defaultdict(set)
    starts, ends = collections.Counter(), collections.Counter()
    headings = collections.defaultdict(set)  # table -> pages with its heading
    for p, page_text in enumerate(pages):
        for kind, n in re.findall(r"#([REH])(\d+)#", page_text):
            n = int(n)
            if kind == "H":
                headings[n].add(p)
                continue
            on_pages[n].add(p)
            (starts if kind == "R" else ends)[n] += 1
    check(len(pages) > 1, label + ": %d pages" % len(pages))
    cut = [k for k, where in on_pages.items() if len(where) > 1]
    check(not cut, label + ": no row cut between two pages (%d rows printed, %d cut: rows %s)"
          % (len(on_pages), len(cut), cut[:5]))
    short = [k for k, (t, cells) in enumerate(rows)
             if starts[k] != cells or ends[k] != cells]
    check(not short, label + ": every cell of the %d rows printed whole, %d rows short: %s"
          % (len(rows), len(short),
             ["row %d of table %d: %d of %d cells begin, %d end"
              % (k, rows[k][0], starts[k], rows[k][1], ends[k]) for k in short[:3]]))
    missing = sorted({(rows[k][0], p) for k, where in on_pages.items() if k < len(rows)
                      for p in where if p not in headings[rows[k][0]]})
    check(not missing, label + ": every page of a table repeats its heading, missing on "
          "(table, page): %s" % missing[:5])


def main():
    inertc, data_dir, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    page = os.path.join(work, "arizona.html")
    subprocess.run([inertc, "--html", page, os.path.join(data_dir, "arizona.dat")], check=True,
                   env=dict(os.environ, SOURCE_DATE_EPOCH="0"), stdout=subprocess.DEVNULL)
    source = open(page, encoding="utf-8").read()
    check(source.count("</body>") == 1, "the page has one end of body for the marks")
    marked = os.path.join(work, "arizona-marked.html")
    with open(marked, "w", encoding="utf-8") as out:
        out.write(source.replace("</body>", MARK + "</body>"))
    rows = rows_of(page)
    print("%d body rows in %d tables" % (len(rows), len({t for t, _ in rows})))

    letter = os.path.join(work, "arizona-letter.pdf")
    if os.path.exists(letter):
        os.remove(letter)
    browser_page.chromium(work, marked, "--print-to-pdf=" + letter, "--no-pdf-header-footer",
                          timeout=900)
    if check(os.path.exists(letter), "letter: chromium --print-to-pdf wrote " + letter):
        check_pdf("letter (--print-to-pdf)", letter, rows)

    a4 = os.path.join(work, "arizona-a4.pdf")
    with cdp_pipe.Browser(browser_page.CHROMIUM, browser_page.FLAGS, work, 900) as browser:
        browser.open(marked)
        data = browser.pdf(210 / 25.4, 297 / 25.4)
    with open(a4, "wb") as out:
        out.write(data)
    check_pdf("A4 (Page.printToPDF)", a4, rows)

    if browser_page.failures:
        print("%d checks failed" % len(browser_page.failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
