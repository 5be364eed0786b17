// Plays an MP4 in a real browser's video element: headless Chromium driven over the DevTools
// protocol (chromiumPipe.js). Loads PAGE (a page with <video id="v"> whose src is the video),
// plays the video to its end in real time, then seeks to each TIME and takes the frame's mean
// colour from a canvas. Prints one JSON object:
// {canPlayType, duration, width, height, played, frames, dropped, means: [[r, g, b], ...]},
// or {error} (exit code 1).
// Usage: node browserPlayback.js CHROMIUM PAGE TIME...
'use strict';
const path = require('path');

const [chromium, page, ...times] = process.argv.slice(2);
if(!chromium || !page || times.length === 0) {
  console.error('Usage: node browserPlayback.js CHROMIUM PAGE TIME...');
  process.exit(2);
}

const { send, stderr, browser } = require('./chromiumPipe').start(chromium);

// Runs in the page: everything the check needs, with a time limit on each wait.
function inPage(times) {
  const v = document.getElementById('v');
  const wait = (event) => new Promise((resolve, reject) => {
    if(v.error)
      return reject(new Error('media error ' + v.error.code + ' ' + v.error.message));
    const timer = setTimeout(() => reject(new Error('no ' + event + ' event within 30 s')), 30000);
    v.addEventListener(event, () => { clearTimeout(timer); resolve(); }, { once: true });
    v.addEventListener('error', () => { clearTimeout(timer); reject(new Error('media error ' + (v.error ? v.error.code + ' ' + v.error.message : ''))); }, { once: true });
  });
  return (async () => {
    if(v.readyState < 2)
      await wait('loadeddata');
    const result = { canPlayType: v.canPlayType('video/mp4; codecs="avc1.640028"'), duration: v.duration, width: v.videoWidth, height: v.videoHeight };
    v.muted = true;
    const ended = wait('ended');
    await v.play();
    await ended;
    result.played = v.currentTime;
    const quality = v.getVideoPlaybackQuality();
    result.frames = quality.totalVideoFrames;
    result.dropped = quality.droppedVideoFrames;
    const canvas = document.createElement('canvas');
    canvas.width = v.videoWidth;
    canvas.height = v.videoHeight;
    const context = canvas.getContext('2d');
    result.means = [];
    for(const time of times) {
      const seeked = wait('seeked');
      v.currentTime = time;
      await seeked;
      context.drawImage(v, 0, 0);
      const pixels = context.getImageData(0, 0, canvas.width, canvas.height).data;
      const sum = [0, 0, 0];
      for(let i = 0; i < pixels.length; i += 4)
        for(let c = 0; c < 3; ++c)
          sum[c] += pixels[i + c];
      result.means.push(sum.map((s) => s / (pixels.length / 4)));
    }
    return JSON.stringify(result);
  })();
}

async function main() {
  const { targetId } = await send('Target.createTarget', { url: 'file://' + path.resolve(page) });
  const { sessionId } = await send('Target.attachToTarget', { targetId, flatten: true });
  // Until the page has its video element.
  for(let tries = 0;; ++tries) {
    const { result } = await send('Runtime.evaluate', { expression: 'document.readyState === "complete" && !!document.getElementById("v")', returnByValue: true }, sessionId);
    if(result.value)
      break;
    if(tries > 300)
      throw new Error('the page did not load');
    await new Promise((resolve) => setTimeout(resolve, 100));
  }
  const answer = await send('Runtime.evaluate', { expression: '(' + inPage.toString() + ')(' + JSON.stringify(times.map(Number)) + ')', awaitPromise: true, returnByValue: true }, sessionId);
  if(answer.exceptionDetails)
    throw new Error(answer.exceptionDetails.exception ? answer.exceptionDetails.exception.description : answer.exceptionDetails.text);
  return answer.result.value;
}

const limit = setTimeout(() => {
  console.log(JSON.stringify({ error: 'no answer within 120 s' }));
  browser.kill('SIGKILL');
  process.exit(1);
}, 120000);
browser.on('error', (error) => {
  console.log(JSON.stringify({ error: 'cannot start ' + chromium + ': ' + error.message }));
  process.exit(1);
});
main().then((json) => {
  console.log(json);
  clearTimeout(limit);
  browser.kill();
  process.exit(0);
}, (error) => {
  console.log(JSON.stringify({ error: error.message, browser: stderr().split('\n').filter((line) => /ERROR|FATAL/.test(line)).slice(-3) }));
  clearTimeout(limit);
  browser.kill();
  process.exit(1);
});
