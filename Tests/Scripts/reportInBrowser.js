// Opens a report's index.html in headless Chromium (chromiumPipe.js) and checks it as a reader
// sees it: every <img> loaded (naturalWidth > 0), the <video> plays (its time advances, or it
// ends), no console error, no uncaught exception, no failed request. With SCREENSHOT, also
// writes a full-page PNG there. Prints one JSON object {images, videoTime, problems: [...]};
// exit code 1 if there is a problem.
// Usage: node reportInBrowser.js CHROMIUM PAGE [SCREENSHOT]
'use strict';
const fs = require('fs');
const path = require('path');

const [chromium, page, screenshot] = process.argv.slice(2);
if(!chromium || !page) {
  console.error('Usage: node reportInBrowser.js CHROMIUM PAGE [SCREENSHOT]');
  process.exit(2);
}
const { send, onEvent, stderr, kill, browser } = require('./chromiumPipe').start(chromium);
const problems = [];
onEvent((message) => {
  const p = message.params || {};
  if(message.method === 'Runtime.consoleAPICalled' && (p.type === 'error' || p.type === 'assert'))
    problems.push('console ' + p.type + ': ' + p.args.map((a) => a.value !== undefined ? a.value : a.description).join(' '));
  else if(message.method === 'Runtime.exceptionThrown')
    problems.push('exception: ' + (p.exceptionDetails.exception ? p.exceptionDetails.exception.description : p.exceptionDetails.text));
  else if(message.method === 'Log.entryAdded' && p.entry.level === 'error')
    problems.push('log error: ' + p.entry.text + (p.entry.url ? ' (' + p.entry.url + ')' : ''));
  else if(message.method === 'Network.loadingFailed' && !p.canceled)
    problems.push('request failed: ' + p.errorText + ' (' + p.type + ')');
});

// Runs in the page: the images' natural widths, then plays the video until its time passes 1 s or it ends.
function inPage() {
  const images = Array.from(document.images).map((image) => ({ src: image.getAttribute('src'), complete: image.complete, width: image.naturalWidth }));
  const video = document.querySelector('video');
  if(!video)
    return Promise.resolve(JSON.stringify({ images, video: null }));
  return new Promise((resolve) => {
    const timer = setTimeout(() => resolve(JSON.stringify({ images, video: { time: video.currentTime, ended: video.ended, error: 'no progress within 30 s' } })), 30000);
    const check = () => {
      if(video.currentTime > 1 || video.ended) {
        clearTimeout(timer);
        resolve(JSON.stringify({ images, video: { time: video.currentTime, ended: video.ended } }));
      }
    };
    video.addEventListener('timeupdate', check);
    video.addEventListener('ended', check);
    video.addEventListener('error', () => { clearTimeout(timer); resolve(JSON.stringify({ images, video: { error: 'media error ' + (video.error ? video.error.code : '') } })); });
    video.muted = true;
    video.play().catch((error) => { clearTimeout(timer); resolve(JSON.stringify({ images, video: { error: 'play: ' + error.message } })); });
  });
}

async function main() {
  const { targetId } = await send('Target.createTarget', { url: 'about:blank' });
  const { sessionId } = await send('Target.attachToTarget', { targetId, flatten: true });
  for(const domain of ['Runtime', 'Log', 'Network', 'Page'])
    await send(domain + '.enable', {}, sessionId);
  await send('Page.navigate', { url: 'file://' + path.resolve(page) }, sessionId);
  for(let tries = 0;; ++tries) {
    const { result } = await send('Runtime.evaluate', { expression: 'document.readyState === "complete"', returnByValue: true }, sessionId);
    if(result.value)
      break;
    if(tries > 300)
      throw new Error('the page did not load');
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
  const answer = await send('Runtime.evaluate', { expression: '(' + inPage.toString() + ')()', awaitPromise: true, returnByValue: true }, sessionId);
  if(answer.exceptionDetails)
    throw new Error(answer.exceptionDetails.exception ? answer.exceptionDetails.exception.description : answer.exceptionDetails.text);
  const state = JSON.parse(answer.result.value);
  if(state.images.length === 0)
    problems.push('no image on the page');
  for(const image of state.images)
    if(!image.complete || !(image.width > 0))
      problems.push('image ' + image.src + ' not loaded');
  if(!state.video)
    problems.push('no video on the page');
  else if(state.video.error)
    problems.push('video: ' + state.video.error);
  if(screenshot) {
    const { contentSize } = await send('Page.getLayoutMetrics', {}, sessionId);
    await send('Emulation.setDeviceMetricsOverride', { width: 1280, height: Math.ceil(contentSize.height), deviceScaleFactor: 1, mobile: false }, sessionId);
    const { data } = await send('Page.captureScreenshot', { format: 'png', captureBeyondViewport: true }, sessionId);
    fs.writeFileSync(screenshot, Buffer.from(data, 'base64'));
  }
  return { images: state.images.length, videoTime: state.video ? state.video.time : null, problems };
}

const limit = setTimeout(() => {
  console.log(JSON.stringify({ problems: ['no answer within 120 s'] }));
  browser.kill('SIGKILL');
  process.exit(1);
}, 120000);
browser.on('error', (error) => {
  console.log(JSON.stringify({ problems: ['cannot start ' + chromium + ': ' + error.message] }));
  process.exit(1);
});
main().then((result) => {
  console.log(JSON.stringify(result));
  clearTimeout(limit);
  kill();
  process.exit(result.problems.length ? 1 : 0);
}, (error) => {
  console.log(JSON.stringify({ problems: [error.message], browser: stderr().split('\n').filter((line) => /ERROR|FATAL/.test(line)).slice(-3) }));
  clearTimeout(limit);
  kill();
  process.exit(1);
});
