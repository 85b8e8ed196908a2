// Opens an `ffl webgl` page in headless Chromium and prints its DOM once the page says it is done
// (title "ffl-ready" or "ffl-error: ..."), or after SECONDS with what it has. Unlike
// --dump-dom's virtual-time budget, this waits for the page itself, however long it loads.
// usage: node dump_page.js PAGE_DIR [SECONDS]
'use strict';
const path = require('path');
const cdp = require('./cdp.js');

async function main() {
  const seconds = Number(process.argv[3] || 300);
  const page = await cdp.open('file://' + path.resolve(process.argv[2], 'index.html'));
  const deadline = Date.now() + seconds * 1000;
  let title = '';
  while (Date.now() < deadline) {
    title = await page.evaluate('document.title').catch(() => '');
    if (title === 'ffl-ready' || title.startsWith('ffl-error')) break;
    await new Promise((r) => setTimeout(r, 200));
  }
  process.stdout.write(await page.evaluate('document.documentElement.outerHTML'));
  await page.close();
}

main().catch((e) => {
  console.error('dump_page: ' + e.message);
  process.exit(1);
});
