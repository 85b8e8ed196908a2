// Headless Chromium (ANGLE on SwiftShader, a temporary profile) driven over the DevTools
// protocol through --remote-debugging-pipe: JSON messages ended by NUL on fds 3 and 4, no
// network. open(url) gives evaluate(expression) in that page, the raw send(), and close().
'use strict';
const {spawn} = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');

async function open(url) {
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'ffl-chromium-'));
  const chromium = spawn('chromium', ['--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
                                      '--user-data-dir=' + profile, '--remote-debugging-pipe', 'about:blank'],
                         {stdio: ['ignore', 'ignore', 'ignore', 'pipe', 'pipe'], detached: true});
  let nextId = 1, buffered = '';
  const waiting = new Map();
  chromium.stdio[4].on('data', (chunk) => {
    buffered += chunk.toString();
    let end;
    while ((end = buffered.indexOf('\0')) >= 0) {
      const message = JSON.parse(buffered.slice(0, end));
      buffered = buffered.slice(end + 1);
      if (message.id && waiting.has(message.id)) {
        waiting.get(message.id)(message);
        waiting.delete(message.id);
      }
    }
  });
  const send = (method, params = {}, sessionId = undefined) => {
    const id = nextId++;
    chromium.stdio[3].write(JSON.stringify({id, method, params, sessionId}) + '\0');
    return new Promise((resolve, reject) =>
      waiting.set(id, (m) => (m.error ? reject(new Error(method + ': ' + m.error.message)) : resolve(m.result))));
  };
  // Chromium's own process group goes, its GPU and renderer processes too, before its profile;
  // a profile a straggler still writes to is left for the system's temporary files.
  const close = () => new Promise((resolve) => {
    chromium.once('exit', () => {
      try {
        fs.rmSync(profile, {recursive: true, force: true, maxRetries: 10, retryDelay: 100});
      } catch (e) {
        console.error('note: ' + profile + ' left behind (' + e.code + ')');
      }
      resolve();
    });
    try {
      process.kill(-chromium.pid, 'SIGKILL');
    } catch (e) {
      chromium.kill('SIGKILL');
    }
  });
  const {targetId} = await send('Target.createTarget', {url});
  const {sessionId} = await send('Target.attachToTarget', {targetId, flatten: true});
  const evaluate = async (expression) => {
    const r = await send('Runtime.evaluate', {expression, returnByValue: true, awaitPromise: true}, sessionId);
    if (r.exceptionDetails) throw new Error('in the page: ' + r.exceptionDetails.text + ' ' + expression);
    return r.result.value;
  };
  return {send: (method, params) => send(method, params, sessionId), evaluate, close};
}

module.exports = {open};
