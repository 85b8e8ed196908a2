// ffl's WebAssembly build under node: its float CPU reference (ffl_web_shade) against the native
// `ffl shade` of the same scene, every vertex, every column. The contract is the exact tier's
// (docs/BATCH.md): 2e-6 + 2.4e-7 x the largest exponent; both builds run the same float code, so
// anything but rounding noise would show a compiler or library difference.
// usage: node check_wasm.js FFL_WEB_JS FFL_EXECUTABLE SCRIPT...
'use strict';
const {execFileSync} = require('child_process');
const fs = require('fs');
const path = require('path');

const [modulePath, ffl, ...scripts] = process.argv.slice(2);
const createFfl = require(path.resolve(modulePath));

function rows(csv) {
  return csv.trim().split('\n').slice(1).map((line) => line.split(',').slice(1).map(Number));
}

createFfl().then((m) => {
  let failures = 0, worst = 0, vertices = 0;
  console.log('ffl ' + m.ccall('ffl_web_version', 'string', [], []) + ' (WebAssembly) against ' +
              execFileSync(ffl, ['--version']).toString().split('\n')[0] + ' (native)');
  for (const script of scripts) {
    const text = fs.readFileSync(script, 'utf8');
    const wasm = m.ccall('ffl_web_shade', 'string', ['string'], [text]);
    const native = execFileSync(ffl, ['shade', script], {stdio: ['ignore', 'pipe', 'ignore'], maxBuffer: 1 << 28}).toString();
    const exponents = [...text.matchAll(/GL_(?:SHININESS|SPOT_EXPONENT)\s*,\s*([0-9.]+)/g)].map((x) => Number(x[1]));
    const bound = 2e-6 + 2.4e-7 * Math.max(0, ...exponents);
    const a = rows(wasm), b = rows(native);
    let d = 0;
    if (wasm.startsWith('error') || a.length !== b.length) {
      d = Infinity;
    } else {
      for (let i = 0; i < a.length; ++i)
        for (let k = 0; k < a[i].length; ++k) {
          const x = a[i][k], y = b[i][k];
          if (!(Number.isNaN(x) && Number.isNaN(y))) d = Math.max(d, Math.abs(x - y));
        }
    }
    const ok = d <= bound;
    if (!ok) ++failures;
    vertices += b.length;
    worst = Math.max(worst, d);
    console.log('  ' + path.basename(script).padEnd(28) + String(b.length).padStart(6) + ' vertices, largest difference ' +
                d.toExponential(2) + ' (bound ' + bound.toExponential(2) + ')' + (ok ? '' : '  FAIL' + (wasm.startsWith('error') ? ': ' + wasm.trim() : '')));
  }
  console.log('WebAssembly reference: ' + scripts.length + ' scenes, ' + vertices + ' vertices, largest difference ' +
              worst.toExponential(2) + ', ' + failures + ' failures');
  process.exit(failures ? 1 : 0);
}).catch((e) => {
  console.log('check_wasm: ' + e);
  process.exit(1);
});
