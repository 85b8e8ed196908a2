// The viewer in a real browser: headless Chromium (ANGLE on SwiftShader) driven over the DevTools
// protocol (cdp.js: --remote-debugging-pipe, no network). Real mouse
// events drag on the canvas and click a checkbox; after each, the next frame must differ:
//   - the drag turns GL_LIGHT0: its position uniform changes, and the lit surface changes while
//     the background stays as it was;
//   - the two-sided checkbox changes the key the page shows;
//   - through both, the per-vertex programs stay within 1e-5 of the CPU reference in the page.
// usage: node check_viewer.js PAGE_DIR (a page that `ffl webgl SCENE --viewer` wrote)
'use strict';
const path = require('path');
const cdp = require('./cdp.js');

let failures = 0;
function check(ok, what) {
  console.log((ok ? 'ok   ' : 'FAIL ') + what);
  if (!ok) ++failures;
}

let page = null;
async function finish(code) {
  if (page) await page.close();
  process.exit(code);
}
setTimeout(() => { console.log('check_viewer: timed out'); finish(1); }, 120000);

async function main() {
  page = await cdp.open('file://' + path.resolve(process.argv[2], 'index.html'));
  const evaluate = page.evaluate;
  const frames = () => evaluate('Number(document.body.dataset.frames || 0)');
  const waitForFrame = async (after) => {
    for (let i = 0; i < 600; ++i) {
      const title = await evaluate('document.title');
      if (title.startsWith('ffl-error')) throw new Error(title);
      if (title === 'ffl-ready' && (await frames()) > after) return;
      await new Promise((r) => setTimeout(r, 100));
    }
    throw new Error('no new frame');
  };
  const snapshot = () => evaluate(`({
    image: document.getElementById('ffl-frame').src,
    key: document.getElementById('ffl-key').textContent,
    difference: Number(document.getElementById('ffl-difference').textContent.split(' ').pop()),
    light: (window.fflLastFrame.primitives.find((p) => p.uniforms).uniforms.find((u) => u.name === 'ffl_light_position') || {}).values
  })`);
  // Pixels that differ between two frames (by more than one level), and how many of those are
  // uncovered (alpha 0) in both.
  const compare = (a, b) => evaluate(`(async () => {
    const load = (src) => new Promise((ok) => { const i = new Image(); i.onload = () => ok(i); i.src = src; });
    const [x, y] = await Promise.all([load(${JSON.stringify(a)}), load(${JSON.stringify(b)})]);
    const pixels = (img) => { const c = document.createElement('canvas'); c.width = img.width; c.height = img.height;
      const g = c.getContext('2d'); g.drawImage(img, 0, 0); return g.getImageData(0, 0, img.width, img.height).data; };
    const p = pixels(x), q = pixels(y);
    let changed = 0, background = 0;
    for (let i = 0; i < p.length; i += 4) {
      const d = Math.max(Math.abs(p[i] - q[i]), Math.abs(p[i + 1] - q[i + 1]), Math.abs(p[i + 2] - q[i + 2]));
      if (d > 1) { ++changed; if (p[i + 3] === 0 && q[i + 3] === 0) ++background; }
    }
    return {changed, background};
  })()`);
  const centre = async (id) => evaluate(`(() => { const r = document.getElementById('${id}').getBoundingClientRect();
    return [r.left + r.width / 2, r.top + r.height / 2]; })()`);
  const mouse = (type, [x, y], buttons) =>
    page.send('Input.dispatchMouseEvent', {type, x, y, button: 'left', buttons, clickCount: type === 'mouseMoved' ? 0 : 1});

  await waitForFrame(0);
  const first = await snapshot();
  check(first.difference <= 1e-5, 'the first frame: per-vertex programs vs the CPU reference ' + first.difference);

  // Drag across the canvas.
  let count = await frames();
  const [cx, cy] = await centre('ffl-canvas');
  await mouse('mousePressed', [cx, cy], 1);
  for (let step = 1; step <= 4; ++step) await mouse('mouseMoved', [cx + 12 * step, cy - 6 * step], 1);
  await mouse('mouseReleased', [cx + 48, cy - 24], 0);
  await waitForFrame(count);
  const dragged = await snapshot();
  const moved = await compare(first.image, dragged.image);
  check(JSON.stringify(dragged.light) !== JSON.stringify(first.light),
        'the drag moved GL_LIGHT0: ffl_light_position ' + JSON.stringify(first.light.slice(0, 4)) + ' -> ' + JSON.stringify(dragged.light.slice(0, 4)));
  check(moved.changed > 200 && moved.background === 0,
        'the drag relit the surface: ' + moved.changed + ' pixels changed, ' + moved.background + ' of them background');
  check(dragged.difference <= 1e-5, 'after the drag: per-vertex programs vs the CPU reference ' + dragged.difference);

  // Click the two-sided checkbox.
  count = await frames();
  const box = await centre('ffl-two-side');
  await mouse('mousePressed', box, 1);
  await mouse('mouseReleased', box, 0);
  await waitForFrame(count);
  const clicked = await snapshot();
  const sided = await compare(dragged.image, clicked.image);
  check(first.key.includes('two_side') && !clicked.key.includes('two_side'),
        'the click turned two-sided lighting off: key "' + first.key + '" -> "' + clicked.key + '"');
  check(sided.changed > 0 && sided.background === 0, 'and the back faces changed: ' + sided.changed + ' pixels, ' + sided.background + ' background');
  check(clicked.difference <= 1e-5, 'after the click: per-vertex programs vs the CPU reference ' + clicked.difference);
  console.log('viewer: ' + (failures ? failures + ' failures' : 'a drag and a click, each drew the frame it should'));
  finish(failures ? 1 : 0);
}

main().catch((e) => { console.log('check_viewer: ' + e.message); finish(1); });
