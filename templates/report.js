/* Reviewer aids for the report page: contents sidebar that marks the section being read, check filters,
 * check permalinks with a copy button. Inlined into index.html; no network, works from file://.
 * Without JavaScript the page reads in full: the sidebar is a plain contents list, code cells are <details>,
 * permalinks are plain links; only the filters and the copy buttons need this script.
 *
 * Markup it reads (written by the assembly):
 *   nav#sidebar a[href^="#"]          contents entries; the section each one targets is marked while read
 *   section.chapter[id^="chapter-"]   one per chapter (id "chapter-<chapter id>")
 *   tr.check.verdict-<v>[id^="check-"]  a check row (verdict pass / query / erratum / fail); data-chapter optional
 *   details.code-cell                 a folded code cell
 *   a[href^="#filter="], a[data-filter]  links to a filtered view: "erratum", "fail", "chapter:<id>",
 *                                     terms joined by "," all apply (e.g. "chapter:r50_hover,erratum")
 */
(function () {
  "use strict";
  var doc = document, root = doc.documentElement;
  root.classList.add("js");

  function $all(sel, el) { return Array.prototype.slice.call((el || doc).querySelectorAll(sel)); }
  function byId(id) { try { return doc.getElementById(decodeURIComponent(id)); } catch (e) { return doc.getElementById(id); } }

  var live = doc.createElement("p");
  live.className = "sr-status";
  live.setAttribute("role", "status");
  live.setAttribute("aria-live", "polite");

  /* ---------------- sidebar: toggle and the section being read ---------------- */
  var nav = doc.getElementById("sidebar");
  var narrow = window.matchMedia ? window.matchMedia("(max-width: 62em)") : { matches: false };
  if (nav) {
    var list = nav.querySelector("ol, ul");
    if (list && !list.id) { list.id = "sidebar-list"; }
    var toggle = doc.createElement("button");
    toggle.type = "button";
    toggle.className = "sidebar-toggle";
    toggle.setAttribute("aria-controls", "sidebar");
    var setCollapsed = function (collapsed) {
      root.classList.toggle("sidebar-collapsed", collapsed);
      toggle.setAttribute("aria-expanded", collapsed ? "false" : "true");
      toggle.textContent = collapsed ? "Contents" : "Hide contents";
    };
    setCollapsed(narrow.matches);
    toggle.addEventListener("click", function () {
      setCollapsed(!root.classList.contains("sidebar-collapsed"));
    });
    doc.body.insertBefore(toggle, doc.body.firstChild);
    nav.addEventListener("click", function (ev) {  // on a narrow screen the overlay gets out of the way after a jump
      if (ev.target.closest && ev.target.closest("a") && narrow.matches) { setCollapsed(true); }
      setTimeout(pin, 0);  // a jump to the section already in the address bar fires no hashchange
    });

    var links = $all("a[href^='#']", nav), targets = [], linkOf = new Map();
    links.forEach(function (a) {
      var t = byId(a.getAttribute("href").slice(1));
      if (t) { targets.push(t); linkOf.set(t, a); }
    });
    var current = null, pinned = null;
    var inView = function (t) {
      var r = t.getBoundingClientRect();
      return t.getClientRects().length > 0 && r.top >= -1 && r.top < window.innerHeight;
    };
    var mark = function () {
      // the section being read: the one just jumped to while it is in view; else the last target whose top is
      // above 30 % of the window height; at the end of the page, the last one in view
      var line = window.innerHeight * 0.3, best = null, lastInView = null;
      var atEnd = window.scrollY + window.innerHeight >= root.scrollHeight - 2;
      for (var i = 0; i < targets.length; i++) {
        var t = targets[i];
        if (t.getClientRects().length === 0) { continue; }  // hidden by a filter
        var top = t.getBoundingClientRect().top;
        if (top <= line) { best = t; }
        if (atEnd && top < window.innerHeight) { lastInView = t; }
      }
      if (atEnd && lastInView) { best = lastInView; }
      if (pinned && linkOf.has(pinned) && inView(pinned)) { best = pinned; }
      var a = best ? linkOf.get(best) : null;
      if (a === current) { return; }
      if (current) { current.classList.remove("active"); current.removeAttribute("aria-current"); }
      current = a;
      if (a) {
        a.classList.add("active");
        a.setAttribute("aria-current", "location");
        var nr = nav.getBoundingClientRect(), ar = a.getBoundingClientRect();
        if (ar.top < nr.top || ar.bottom > nr.bottom) { nav.scrollTop += ar.top - nr.top - nr.height / 3; }
      }
    };
    var pending = false;
    var schedule = function () {
      if (pending) { return; }
      pending = true;
      window.requestAnimationFrame(function () { pending = false; mark(); });
    };
    if ("IntersectionObserver" in window) {
      var io = new IntersectionObserver(schedule, { rootMargin: "0px 0px -70% 0px", threshold: [0, 1] });
      targets.forEach(function (t) { io.observe(t); });
    }
    window.addEventListener("scroll", schedule, { passive: true });  // long sections: no crossing for a while
    var pin = function () {
      var h = location.hash.slice(1);
      pinned = h && h.indexOf("filter=") !== 0 ? byId(h) : null;
      schedule();
    };
    var unpin = function () { if (pinned) { pinned = null; schedule(); } };
    ["wheel", "touchmove", "keydown"].forEach(function (e) { window.addEventListener(e, unpin, { passive: true }); });
    window.addEventListener("hashchange", pin);
    if (location.hash) { pin(); }
    schedule();
  }

  /* ---------------- wide equations and tables that scroll: reachable from the keyboard ---------------- */
  $all(".eq-body, table.data, table.matrix, .fig-body, pre, .output_subarea, .jp-OutputArea-output").forEach(function (el) {
    if (el.scrollWidth > el.clientWidth + 1 && !el.hasAttribute("tabindex")) {
      el.setAttribute("tabindex", "0");
      if (el.tagName !== "TABLE" && !el.getAttribute("aria-label") && !el.getAttribute("role")) {
        var lab = el.closest(".equation, table, figure");
        el.setAttribute("role", "region");
        el.setAttribute("aria-label", lab && lab.id ? "scrollable " + lab.id : "scrollable content");
      }
    }
  });

  /* ---------------- check rows: chapter, permalink, copy button ---------------- */
  var rows = $all("tr.check");
  rows.forEach(function (tr) {
    if (!tr.dataset.chapter) {
      var sec = tr.closest("section.chapter");
      tr.dataset.chapter = sec && sec.id.indexOf("chapter-") === 0 ? sec.id.slice(8)
        : (tr.id ? tr.id.replace(/^check-/, "").split(".")[0] : "");
    }
    var m = /(?:^|\s)verdict-(\w+)/.exec(tr.className);
    tr.dataset.verdict = m ? m[1] : "";
    if (!tr.id) { return; }
    var cell = tr.cells[0];
    if (!cell) { return; }
    var cid = tr.id.replace(/^check-/, "");
    if (!cell.querySelector("a.permalink")) {
      var a = doc.createElement("a");
      a.className = "permalink";
      a.href = "#" + tr.id;
      a.setAttribute("aria-label", "Permalink to check " + cid);
      a.textContent = "#";
      cell.appendChild(a);
    }
    var b = doc.createElement("button");
    b.type = "button";
    b.className = "copy-link";
    b.setAttribute("aria-label", "copy link to check " + cid);
    b.textContent = "copy link";
    cell.appendChild(b);
  });

  function pageUrl(hash) { return location.href.split("#")[0] + "#" + hash; }
  function copyText(text, done) {
    var fallback = function () {
      var ta = doc.createElement("textarea"), ok = false;
      ta.value = text;
      ta.setAttribute("readonly", "");
      ta.style.position = "fixed";
      ta.style.opacity = "0";
      doc.body.appendChild(ta);
      ta.select();
      try { ok = doc.execCommand("copy"); } catch (e) { ok = false; }
      doc.body.removeChild(ta);
      done(ok);
    };
    if (navigator.clipboard && window.isSecureContext) {
      navigator.clipboard.writeText(text).then(function () { done(true); }, fallback);
    } else { fallback(); }
  }
  doc.addEventListener("click", function (ev) {
    var b = ev.target.closest ? ev.target.closest("button.copy-link") : null;
    if (!b) { return; }
    var tr = b.closest("tr"), url = pageUrl(tr.id);
    b.dataset.url = url;
    copyText(url, function (ok) {
      b.textContent = ok ? "copied" : "copy failed";
      live.textContent = ok ? "Link copied: " + url : "Copy this link: " + url;
      setTimeout(function () { b.textContent = "copy link"; }, 2000);
    });
  });

  /* ---------------- filters ---------------- */
  var main = doc.querySelector("main") || doc.body;
  var chapters = $all("section.chapter[id^='chapter-']").map(function (s) {
    var h = s.querySelector("h1");
    return { id: s.id.slice(8), title: h ? h.textContent.trim() : s.id.slice(8), el: s };
  });
  var bar = doc.createElement("div");
  bar.className = "filter-bar";
  bar.id = "filter-bar";
  bar.setAttribute("role", "region");
  bar.setAttribute("aria-label", "Check filters");
  var label = doc.createElement("span");
  label.textContent = "Checks: ";
  bar.appendChild(label);
  var mk = function (text, filter) {
    var a = doc.createElement("a");
    a.href = "#filter=" + filter;
    a.className = "filter-link";
    a.dataset.filterValue = filter;
    a.textContent = text;
    bar.appendChild(a);
    bar.appendChild(doc.createTextNode(" "));
    return a;
  };
  mk("all", "all");
  if (doc.querySelector("tr.check.verdict-query")) { mk("only queries", "query"); }
  mk("only errata", "erratum");
  mk("only fails", "fail");
  var sel = doc.createElement("select");
  sel.id = "filter-chapter";
  sel.setAttribute("aria-label", "Only the checks of one chapter");
  var opt0 = doc.createElement("option");
  opt0.value = "";
  opt0.textContent = "one chapter\u2026";
  sel.appendChild(opt0);
  chapters.forEach(function (c) {
    var o = doc.createElement("option");
    o.value = c.id;
    o.textContent = c.title;
    sel.appendChild(o);
  });
  sel.addEventListener("change", function () {
    location.hash = sel.value ? "filter=chapter:" + sel.value : "filter=all";
  });
  bar.appendChild(sel);
  var codeBtn = doc.createElement("button");
  codeBtn.type = "button";
  codeBtn.className = "code-toggle";
  codeBtn.textContent = "unfold all code";
  codeBtn.addEventListener("click", function () {
    var open = codeBtn.textContent.indexOf("unfold") === 0;
    $all("details.code-cell").forEach(function (d) { d.open = open; });
    codeBtn.textContent = open ? "fold all code" : "unfold all code";
  });
  if (doc.querySelector("details.code-cell")) { bar.appendChild(doc.createTextNode(" ")); bar.appendChild(codeBtn); }
  var status = doc.createElement("p");
  status.className = "filter-status";
  status.id = "filter-status";
  bar.appendChild(status);
  bar.appendChild(live);
  main.insertBefore(bar, main.firstChild);

  function parseFilter(text) {
    var f = { verdicts: [], chapter: null, text: text };
    text.split(",").forEach(function (term) {
      term = term.trim();
      if (!term || term === "all") { return; }
      if (term.indexOf("chapter:") === 0) { f.chapter = term.slice(8); }
      else { f.verdicts.push(term); }
    });
    f.active = f.verdicts.length > 0 || f.chapter !== null;
    return f;
  }
  function matches(tr, f) {
    return (f.chapter === null || tr.dataset.chapter === f.chapter) &&
      (f.verdicts.length === 0 || f.verdicts.indexOf(tr.dataset.verdict) >= 0);
  }
  function describe(f) {
    var what = f.verdicts.length ? f.verdicts.map(function (v) { return v === "erratum" ? "errata" : (v === "query" ? "queries" : v + "s"); }).join(" and ")
      : "all checks";
    if (f.chapter !== null) {
      var c = chapters.filter(function (x) { return x.id === f.chapter; })[0];
      what += " of chapter \u201c" + (c ? c.title : f.chapter) + "\u201d";
    }
    return what;
  }
  var keepClass = "filter-keep";
  function applyFilter(f) {
    $all("." + keepClass).forEach(function (el) { el.classList.remove(keepClass); });
    $all("table.checks.filter-empty").forEach(function (t) { t.classList.remove("filter-empty"); });
    root.classList.toggle("filtered", f.active);
    $all("a.filter-link").forEach(function (a) {
      if (a.dataset.filterValue === (f.active ? f.text : "all")) { a.setAttribute("aria-current", "true"); }
      else { a.removeAttribute("aria-current"); }
    });
    sel.value = f.chapter !== null && f.verdicts.length === 0 ? f.chapter : "";
    var shown = 0, total = 0;
    rows.forEach(function (tr) {
      var ok = !f.active || matches(tr, f);
      tr.hidden = !ok;
      if (tr.id) { total += 1; if (ok) { shown += 1; } }
    });
    if (f.active) {
      $all("table.checks").forEach(function (t) {
        var any = $all("tr.check", t).some(function (tr) { return !tr.hidden; });
        if (!any) { t.classList.add("filter-empty"); return; }
        // keep the table's top-level block in its chapter (and the chapter's title) visible
        var el = t;
        while (el.parentElement && !el.parentElement.classList.contains("chapter")) { el = el.parentElement; }
        if (el.parentElement) {
          el.classList.add(keepClass);
          el.parentElement.classList.add(keepClass);
          var h = el.parentElement.querySelector(".filter-title");
          if (h) { h.classList.add(keepClass); }
        }
      });
      status.textContent = "Showing " + shown + " of " + total + " checks: " + describe(f) + ". ";
      var clear = doc.createElement("a");
      clear.href = "#filter=all";
      clear.textContent = "Show the whole report";
      status.appendChild(clear);
    } else {
      status.textContent = "";
    }
    return shown;
  }
  chapters.forEach(function (c) {  // chapter titles for the filtered view (the chapter text itself is hidden)
    var p = doc.createElement("p");
    p.className = "filter-title";
    var a = doc.createElement("a");
    a.href = "#sec-" + c.id;
    a.textContent = c.title;
    p.appendChild(a);
    c.el.insertBefore(p, c.el.firstChild);
  });

  function onHash() {
    var h = location.hash.slice(1);
    try { h = decodeURIComponent(h); } catch (e) { /* keep as is */ }
    if (h.indexOf("filter=") === 0) {
      applyFilter(parseFilter(h.slice(7)));
      bar.scrollIntoView();
      return;
    }
    var t = h ? doc.getElementById(h) : null;
    if (t) {
      if (root.classList.contains("filtered") && (t.hidden || t.offsetParent === null)) { applyFilter(parseFilter("all")); }
      var d = t.closest ? t.closest("details") : null;
      if (d && !d.open) { d.open = true; }
      if (h.indexOf("filter=") !== 0) { t.scrollIntoView(); }
    }
  }
  doc.addEventListener("click", function (ev) {
    var a = ev.target.closest ? ev.target.closest("a[data-filter]") : null;
    if (!a) { return; }
    ev.preventDefault();
    var want = "#filter=" + a.dataset.filter;
    if (location.hash === want) { onHash(); } else { location.hash = want; }
  });
  window.addEventListener("hashchange", onHash);
  if (location.hash) { onHash(); }

  window.reportFilter = function (text) { return applyFilter(parseFilter(text)); };  // for tests and the console
})();
