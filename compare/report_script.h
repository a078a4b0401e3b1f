// The script of index.html: the reference/test toggle, the magnifier (with each pixel's verdict),
// and a self-test run by tests/compare/test_html.sh in headless Chromium (index.html#selftest).
// Plain JavaScript, no network: the magnifier's numbers come from each case's probe.js
// (pixel_probe.h), loaded with a <script> element when first needed, since a page opened from
// disk cannot read its PNGs' pixels; the rules and the probe's layout from window.RASTER_PAGE.
#pragma once

namespace ro {

inline constexpr const char* REPORT_SCRIPT = R"JS(
(function () {
  'use strict';
  // The class names, the rules (by RuleId) and the probe's layout, from the page (report_html.cpp).
  const PAGE = window.RASTER_PAGE, CLASSES = PAGE.classes, RULES = PAGE.rules, PROBE = PAGE.probe;
  const RADIUS = 5, ZOOM = 12;
  const errors = [];
  window.addEventListener('error', e => errors.push(String(e.message)));

  // probe.js files: rasterProbe(file, {x, y, w, h, data}) once loaded.
  const probes = {}, waiting = {};
  // A probe.js of another layout (an older raster's, copied by --merge) is not read at all.
  const otherLayout = {};
  window.rasterProbe = function (file, region) {
    const text = atob(region.data), bytes = new Uint8Array(text.length);
    for (let i = 0; i < text.length; ++i) bytes[i] = text.charCodeAt(i);
    region.view = new DataView(bytes.buffer);
    otherLayout[file] = bytes.length !== region.w * region.h * PROBE.pixelBytes;
    probes[file] = otherLayout[file] ? null : region;
    (waiting[file] || []).forEach(f => f(probes[file]));
    delete waiting[file];
  };
  function loadProbe(img, done) {
    const file = img.dataset.probe;
    if (!file) return done(null);
    if (file in probes) return done(probes[file]);
    if (waiting[file]) return void waiting[file].push(done);
    waiting[file] = [done];
    const script = document.createElement('script');
    script.src = img.dataset.probeUrl;
    script.onerror = () => { probes[file] = null; (waiting[file] || []).forEach(f => f(null)); delete waiting[file]; };
    document.head.appendChild(script);
  }

  // The toggle: the reference thumbnail shows the test image in its place, and back.
  function flip(button) {
    const img = document.getElementById(button.dataset.target);
    const test = img.dataset.side !== 'test';
    img.dataset.side = test ? 'test' : 'reference';
    img.src = test ? img.dataset.testSrc : img.dataset.refSrc;
    img.parentElement.setAttribute('href', img.getAttribute('src'));
    img.nextElementSibling.textContent = test ? 'test' : 'reference';
    button.textContent = test ? 'show reference' : 'show test';
  }

  // The magnifier: both sides' pixels around the pointer, enlarged, and their numbers.
  const lens = document.createElement('div');
  lens.id = 'lens';
  lens.innerHTML = '<div class="lens-images"><figure><canvas></canvas><figcaption>reference</figcaption></figure>' +
                   '<figure><canvas></canvas><figcaption>test</figcaption></figure></div><table class="num"></table>';
  const canvases = lens.querySelectorAll('canvas');
  const side = 2 * RADIUS + 1;
  canvases.forEach(c => { c.width = c.height = side * ZOOM; });
  const sources = {};
  function source(url) {
    if (!sources[url]) { sources[url] = new Image(); sources[url].src = url; }
    return sources[url];
  }
  function draw(canvas, url, column, row) {
    const ctx = canvas.getContext('2d'), image = source(url);
    ctx.imageSmoothingEnabled = false;
    ctx.fillStyle = '#000';
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    const paint = () => {
      ctx.drawImage(image, column - RADIUS, row - RADIUS, side, side, 0, 0, side * ZOOM, side * ZOOM);
      // The pixel under the pointer: a black and a white ring, visible on any colour.
      [['#000', 4], ['#fff', 2]].forEach(([colour, width]) => {
        ctx.strokeStyle = colour;
        ctx.lineWidth = width;
        ctx.strokeRect(RADIUS * ZOOM, RADIUS * ZOOM, ZOOM, ZOOM);
      });
    };
    if (image.complete) paint(); else image.onload = paint;
  }
  function sideText(view, at) {
    const rgb = [view.getUint8(at), view.getUint8(at + 1), view.getUint8(at + 2)];
    const depth = view.getFloat32(at + 3, true), object = view.getInt32(at + 7, true);
    const triangle = view.getInt32(at + 11, true), texel = view.getInt32(at + 15, true);
    return [rgb.join(', '), isNaN(depth) ? 'n/a' : depth.toPrecision(7),
            object < 0 ? 'none' : object + ':' + triangle, texel < 0 ? 'none' : String(texel)];
  }
  function esc(s) {
    return String(s).replace(/[&<>"']/g, c => ({'&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;'})[c]);
  }
  function figureText(f) { return isNaN(f) ? 'n/a' : !isFinite(f) ? (f < 0 ? '-inf' : 'inf') : String(+f.toPrecision(4)); }
  // The pixel's rule (0: same, or no verdicts) and figure, at byte `at` of its record.
  function verdictOf(view, at) {
    const id = view.getUint8(at + PROBE.ruleOffset);
    return {rule: id ? RULES[id - 1] : null, id: id, figure: view.getFloat32(at + PROBE.figureOffset, true)};
  }
  function verdictText(v, cls) {
    if (!v.id) return cls ? 'no verdict' : 'same';
    if (!v.rule) return 'unknown rule ' + v.id;
    return '<span class="verdict ' + (v.rule.allows ? 'allowed">allowed' : 'error">error') + '</span> ' +
           esc(v.rule.name) + ', figure ' + figureText(v.figure) + ' <span class="note">(' + esc(v.rule.figure) + ')</span>';
  }
  function readout(img, region, x, y) {
    const table = lens.querySelector('table');
    const head = '<tr><th>(' + x + ', ' + y + ')</th><th>reference</th><th>test</th></tr>';
    if (!region || x < region.x || y < region.y || x >= region.x + region.w || y >= region.y + region.h) {
      table.innerHTML = head + '<tr><td colspan="3">' + (region
        ? 'numbers only in x ' + region.x + '..' + (region.x + region.w - 1) + ', y ' + region.y + '..' +
          (region.y + region.h - 1) + ' (around the worst error, else the worst difference)'
        : otherLayout[img.dataset.probe] ? 'its probe.js has another layout (an older raster wrote it)'
        : 'no pixel data for this case') + '</td></tr>';
      return;
    }
    const at = ((y - region.y) * region.w + (x - region.x)) * PROBE.pixelBytes, cls = region.view.getUint8(at);
    const a = sideText(region.view, at + PROBE.sideOffset), b = sideText(region.view, at + PROBE.sideOffset + PROBE.sideBytes);
    const rows = ['colour', 'depth', 'winner (object:triangle)', 'texel'];
    table.innerHTML = head + '<tr><td>class</td><td colspan="2">' + CLASSES[cls] + '</td></tr>' +
      '<tr><td>verdict</td><td colspan="2" class="lens-verdict">' + verdictText(verdictOf(region.view, at), cls) + '</td></tr>' +
      rows.map((name, i) => '<tr><td>' + name + '</td><td>' + a[i] + '</td><td>' + b[i] + '</td></tr>').join('');
  }
  function magnify(img, clientX, clientY, done) {
    const box = img.getBoundingClientRect(), w = +img.dataset.w, h = +img.dataset.h;
    const column = Math.min(w - 1, Math.max(0, Math.floor((clientX - box.left) / box.width * w)));
    const row = Math.min(h - 1, Math.max(0, Math.floor((clientY - box.top) / box.height * h)));
    const x = column, y = h - 1 - row;  // the report's coordinates: y up from the bottom row
    draw(canvases[0], img.dataset.refSrc, column, row);
    draw(canvases[1], img.dataset.testSrc, column, row);
    lens.style.display = 'block';
    const left = clientX + 24 + lens.offsetWidth > window.innerWidth ? clientX - 24 - lens.offsetWidth : clientX + 24;
    lens.style.left = Math.max(0, left) + 'px';
    lens.style.top = Math.max(0, Math.min(clientY - 40, window.innerHeight - lens.offsetHeight)) + 'px';
    lens.dataset.x = x, lens.dataset.y = y;
    loadProbe(img, region => {
      if (lens.dataset.x == x && lens.dataset.y == y) readout(img, region, x, y);
      if (done) done();
    });
  }

  function selftest() {
    const problems = [];
    if (!document.querySelector('table.matrix td.cell a[href^="#case-"]')) problems.push('no matrix cell linking to a case');
    const button = document.querySelector('button.flip');
    if (!button) return finish(problems.concat('no toggle'));
    const img = document.getElementById(button.dataset.target), before = img.getAttribute('src');
    button.click();
    if (img.getAttribute('src') === before || img.getAttribute('src') !== img.dataset.testSrc) problems.push('the toggle did not show the test image');
    button.click();
    if (img.getAttribute('src') !== before) problems.push('the toggle did not bring the reference back');
    // Point at the middle of the case's probe region (where the magnifier has numbers).
    loadProbe(img, region => {
      if (!region) return finish(problems.concat('no probe data for ' + img.dataset.probe));
      const x = region.x + (region.w >> 1), y = region.y + (region.h >> 1);
      pointAt(img, x, y, () => {
        const text = lens.textContent;
        if (!/depth/.test(text) || !/winner/.test(text) || lens.dataset.x != x || lens.dataset.y != y)
          problems.push('the magnifier shows no pixel data at (' + x + ', ' + y + '): ' + text);
        checkVerdict(problems, checked => finish(problems, ['matrix', 'toggle', 'magnifier'].concat(checked)));
      });
    });
  }
  // The magnifier over pixel (x, y) (y up) of a probed image.
  function pointAt(img, x, y, done) {
    const box = img.getBoundingClientRect(), w = +img.dataset.w, h = +img.dataset.h;
    magnify(img, box.left + (x + 0.5) / w * box.width, box.top + (h - 1 - y + 0.5) / h * box.height, done);
  }
  // The first case with judged pixels: its probe must hold a pixel with a rule, and the magnifier
  // over it must name the rule, its verdict and its figure. Without judged pixels, nothing to check.
  function checkVerdict(problems, done) {
    const img = Array.from(document.querySelectorAll('img.probe[data-probe]')).find(i => +i.dataset.judged > 0);
    if (!img) return done([]);
    loadProbe(img, region => {
      if (!region) { problems.push('no probe data for ' + img.dataset.probe); return done([]); }
      for (let i = 0; i < region.w * region.h; ++i) {
        const v = verdictOf(region.view, i * PROBE.pixelBytes);
        if (!v.id) continue;
        const x = region.x + i % region.w, y = region.y + Math.floor(i / region.w);
        return pointAt(img, x, y, () => {
          const cell = lens.querySelector('.lens-verdict'), text = cell ? cell.textContent : '';
          const want = v.rule ? (v.rule.allows ? 'allowed' : 'error') + ' ' + v.rule.name + ', figure ' + figureText(v.figure) : '?';
          if (!v.rule || text.indexOf(want) !== 0)
            problems.push('the magnifier at (' + x + ', ' + y + ') shows verdict "' + text + '", not "' + want + '"');
          done(['verdict']);
        });
      }
      problems.push(img.dataset.probe + ': ' + img.dataset.judged + ' judged pixels, none with a rule in the probe');
      done([]);
    });
  }
  function finish(problems, checked) {
    problems = problems.concat(errors.map(e => 'script error: ' + e));
    const result = document.createElement('pre');
    result.id = 'selftest-result';
    result.dataset.checked = (checked || []).join(' ');
    result.textContent = problems.length ? 'selftest: FAIL: ' + problems.join('; ') : 'selftest: pass';
    document.body.appendChild(result);
    document.title = result.textContent;
  }

  document.addEventListener('DOMContentLoaded', () => {
    document.body.appendChild(lens);
    document.querySelectorAll('button.flip').forEach(b => b.addEventListener('click', () => flip(b)));
    document.querySelectorAll('img.probe').forEach(img => {
      img.addEventListener('mousemove', e => magnify(img, e.clientX, e.clientY));
      img.addEventListener('mouseleave', () => { lens.style.display = 'none'; });
    });
    if (location.hash === '#selftest') selftest();
  });
})();
)JS";

}  // namespace ro
