// Headless Chromium driven over the DevTools protocol on its pipe (--remote-debugging-pipe, no
// packages needed): the one plumbing of the browser tests (browserPlayback.js, reportInBrowser.js).
// start(CHROMIUM) gives { send(method, params, sessionId) -> Promise of the result,
// onEvent(handler(message)) for the protocol's events, stderr() (the browser's), kill(), browser }.
'use strict';
const { spawn } = require('child_process');

function start(chromium) {
  const browser = spawn(chromium, ['--headless', '--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--remote-debugging-pipe', '--autoplay-policy=no-user-gesture-required',
    '--allow-file-access-from-files', '--mute-audio', 'about:blank'], { stdio: ['ignore', 'ignore', 'pipe', 'pipe', 'pipe'] });
  let stderr = '';
  browser.stdio[2].on('data', (chunk) => { stderr += chunk; });
  const toBrowser = browser.stdio[3], fromBrowser = browser.stdio[4];

  // The protocol: JSON messages ended by NUL bytes, answers matched by id.
  let nextId = 0, received = '';
  const waiting = new Map(), handlers = [];
  fromBrowser.on('data', (chunk) => {
    received += chunk;
    for(let end = received.indexOf('\0'); end >= 0; end = received.indexOf('\0')) {
      const message = JSON.parse(received.slice(0, end));
      received = received.slice(end + 1);
      if(message.id !== undefined && waiting.has(message.id)) {
        waiting.get(message.id)(message);
        waiting.delete(message.id);
      }
      else if(message.method)
        handlers.forEach((handler) => handler(message));
    }
  });
  function send(method, params = {}, sessionId = undefined) {
    return new Promise((resolve, reject) => {
      const message = { id: ++nextId, method, params };
      if(sessionId)
        message.sessionId = sessionId;
      waiting.set(message.id, (answer) => (answer.error ? reject(new Error(method + ': ' + answer.error.message)) : resolve(answer.result)));
      toBrowser.write(JSON.stringify(message) + '\0');
    });
  }
  return { send, onEvent: (handler) => handlers.push(handler), stderr: () => stderr, kill: () => browser.kill(), browser };
}

module.exports = { start };
