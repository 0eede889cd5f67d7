// The report page's glue: draws the figures the page carries (Plotly does the
// charts), sorts and filters its tables, and redraws the orbit and spectrum of
// the run chosen. window.studyrunReport says what was drawn, for the browser
// test (tests/report/test_report.py) and for a reader's console.
(function () {
  "use strict";
  var report = { figures: 0, rendered: 0, failed: [], ready: false };
  window.studyrunReport = report;

  function data(id) { return JSON.parse(document.getElementById(id).textContent); }

  function draw(div, fig) {
    return Plotly.newPlot(div, fig.data, fig.layout, { responsive: true, displaylogo: false })
      .then(function () { report.rendered += 1; })
      .catch(function (e) { report.failed.push(div.id + ": " + e); console.error(e); });
  }

  // Client coordinates of point `index` of trace `trace` of a figure (for a
  // test's real mouse hover): the axes' own data-to-pixel maps.
  report.pointAt = function (id, trace, index) {
    var gd = document.getElementById(id);
    var t = gd._fullData[trace];
    var xa = gd._fullLayout[(t.xaxis || "x").replace("x", "xaxis")];
    var ya = gd._fullLayout[(t.yaxis || "y").replace("y", "yaxis")];
    var box = gd.getBoundingClientRect();
    return { x: box.left + xa._offset + xa.l2p(xa.d2l(t.x[index])),
             y: box.top + ya._offset + ya.l2p(ya.d2l(t.y[index])) };
  };

  // --- tables: click a heading to sort (numbers as numbers), type to filter
  function cellValue(row, i) {
    var text = row.cells[i].textContent.trim();
    var n = Number(text);
    return text !== "" && !isNaN(n) ? n : text.toLowerCase();
  }
  function sortable(table) {
    var heads = table.tHead.rows[0].cells;
    Array.prototype.forEach.call(heads, function (th, i) {
      th.addEventListener("click", function () {
        var body = table.tBodies[0];
        var rows = Array.prototype.slice.call(body.rows);
        var up = th.getAttribute("data-sort") !== "up";
        Array.prototype.forEach.call(heads, function (h) { h.removeAttribute("data-sort"); });
        th.setAttribute("data-sort", up ? "up" : "down");
        rows.sort(function (a, b) {
          var x = cellValue(a, i), y = cellValue(b, i);
          if (typeof x !== typeof y) { x = String(x); y = String(y); }
          return (x < y ? -1 : x > y ? 1 : 0) * (up ? 1 : -1);
        });
        rows.forEach(function (r) { body.appendChild(r); });
      });
    });
    var filter = document.querySelector('input[data-filter="' + table.id + '"]');
    if (filter) {
      filter.addEventListener("input", function () {
        var words = filter.value.toLowerCase().split(/\s+/).filter(Boolean);
        Array.prototype.forEach.call(table.tBodies[0].rows, function (r) {
          var text = r.textContent.toLowerCase();
          r.style.display = words.every(function (w) { return text.indexOf(w) >= 0; }) ? "" : "none";
        });
      });
    }
  }

  // --- the run chosen: its orbit and spectrum
  function orbits() {
    var select = document.getElementById("run-select");
    if (!select) return null;
    var runs = data("runs-data");
    function show(i) {
      select.value = String(i);
      Plotly.react("fig-orbit", runs[i].orbit.data, runs[i].orbit.layout);
      Plotly.react("fig-spectrum", runs[i].spectrum.data, runs[i].spectrum.layout);
    }
    select.addEventListener("change", function () { show(Number(select.value)); });
    report.showRun = show;
    // A click on a run of the regime map chooses it (when its series is stored).
    var map = document.getElementById("fig-regime-map");
    if (map) {
      map.on("plotly_click", function (ev) {
        var p = ev.points[0];
        var key = p.customdata;
        for (var i = 0; i < runs.length; i++) {
          if (runs[i].key === key) { show(i); document.getElementById("orbits").scrollIntoView(); return; }
        }
      });
    }
    return runs;
  }

  document.addEventListener("DOMContentLoaded", function () {
    var figures = data("figures-data");
    var divs = document.querySelectorAll("div.figure");
    report.figures = divs.length;
    var pending = [];
    Array.prototype.forEach.call(divs, function (div) {
      var fig = figures[div.id];
      if (!fig) { report.failed.push(div.id + ": no figure data"); return; }
      pending.push(draw(div, fig));
    });
    Array.prototype.forEach.call(document.querySelectorAll("table.sortable"), sortable);
    Promise.all(pending).then(function () { orbits(); report.ready = true; });
  });
})();
