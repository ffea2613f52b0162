// Browser test of `slung view` pages: Debian's chromium, headless, software
// WebGL (SwiftShader), driven by playwright-core from the build tree.
// usage: node browser_test.cjs NODE_MODULES_DIR PAGES_DIR
// PAGES_DIR holds run.html, compare.html, partial.html, slack.html,
// campaign.html (written by make_fixtures.py). Every page must load without
// console errors and without requesting anything but its own file, draw a
// first frame, and respond to the slider.
'use strict';
const path = require('path');
const assert = require('assert/strict');
const { chromium } = require(path.resolve(process.argv[2], 'playwright-core'));
const pagesDir = path.resolve(process.argv[3]);

const CHROMIUM_ARGS = ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--no-first-run', '--disable-quic'];

async function openPage(browser, name) {
  const url = 'file://' + path.join(pagesDir, name);
  const context = await browser.newContext({ viewport: { width: 900, height: 700 } });
  const page = await context.newPage();
  const errors = [], foreign = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await context.route('**/*', (route) => {
    const u = route.request().url();
    if (u === url || u.startsWith('data:') || u.startsWith('blob:')) return route.continue();
    foreign.push(u);
    return route.abort();
  });
  await page.goto(url);
  await page.waitForSelector('body[data-rendered="1"]', { timeout: 60000 });
  return { page, context, errors, foreign, url };
}

async function nextFrames(page) {
  await page.evaluate(() => new Promise((done) =>
    requestAnimationFrame(() => requestAnimationFrame(done))));
}

async function setSlider(page, frame) {
  await page.$eval('#slider', (e, f) => {
    e.value = String(f);
    e.dispatchEvent(new Event('input'));
  }, frame);
  await nextFrames(page);
  return Number(await page.getAttribute('body', 'data-frame'));
}

async function sceneShot(page) {
  return page.locator('#scene canvas').screenshot();
}

function finish(name, opened) {
  assert.deepEqual(opened.errors, [], `${name}: console errors`);
  assert.deepEqual(opened.foreign, [], `${name}: requests other than the page itself`);
  console.log(`ok ${name}: no console errors, no network request`);
}

async function checkRun(browser, name) {
  const opened = await openPage(browser, name);
  const { page } = opened;
  assert.equal(await page.getAttribute('body', 'data-frame'), '0', `${name}: first frame`);
  const count = await page.evaluate(() => window.slungViewer.frameCount);
  const before = await sceneShot(page);
  const target = Math.floor(count * 0.9);
  assert.equal(await setSlider(page, target), target, `${name}: slider sets data-frame`);
  const after = await sceneShot(page);
  assert.ok(!before.equals(after), `${name}: moving the slider changes the pixels`);
  console.log(`ok ${name}: rendered, slider 0 -> ${target} of ${count} changes frame and pixels`);
  return opened;
}

async function checkSlack(browser) {
  const opened = await openPage(browser, 'slack.html');
  const { page } = opened;
  const track = await page.evaluate(() => {
    const tr = window.slungViewer.data.tracks[0];
    return { taut: tr.cable_taut, n: window.slungViewer.data.n_quads };
  });
  const frames = track.taut.length / track.n;
  let slackFrame = -1, tautFrame = -1;
  for (let i = 0; i < frames; ++i) {
    const row = track.taut.slice(i * track.n, (i + 1) * track.n);
    if (slackFrame < 0 && row[0] < 0.5) slackFrame = i;
    if (tautFrame < 0 && row.every((v) => v >= 0.5) && i > 0) tautFrame = i;
  }
  assert.ok(slackFrame > 0, 'slack.html: the fixture has a slack interval on cable 1');
  assert.ok(tautFrame > 0, 'slack.html: the fixture has a taut frame');
  await setSlider(page, tautFrame);
  const taut = await page.getAttribute('body', 'data-cables');
  const tautShot = await sceneShot(page);
  await setSlider(page, slackFrame);
  const slack = await page.getAttribute('body', 'data-cables');
  assert.equal(taut.split(',')[0], 'taut', 'slack.html: cable 1 drawn taut at a taut frame');
  assert.equal(slack.split(',')[0], 'slack', 'slack.html: cable 1 drawn slack in the interval');
  const style = await page.evaluate(() => document.getElementById('readout').textContent);
  assert.match(style, /T1=[0-9.]+N \(slack\)/, 'slack.html: the readout marks cable 1 slack');
  // The cables are drawn (pixels change when they are hidden), also while slack.
  const slackShot = await sceneShot(page);
  assert.ok(!tautShot.equals(slackShot), 'slack.html: the taut and slack frames differ');
  await page.evaluate(() => window.slungViewer.setCablesVisible(false));
  await nextFrames(page);
  assert.ok(!slackShot.equals(await sceneShot(page)), 'slack.html: the slack cables are drawn');
  await page.evaluate(() => window.slungViewer.setCablesVisible(true));
  // At the last frame (the payload 2.3 m above its start), from the side, 2 m
  // away: the cables are drawn there too.
  await setSlider(page, frames - 1);
  await page.evaluate(() => window.slungViewer.lookAtPayload(2.0, [-1, 0, 0]));
  await nextFrames(page);
  const lastShot = await sceneShot(page);
  await page.evaluate(() => window.slungViewer.setCablesVisible(false));
  await nextFrames(page);
  assert.ok(!lastShot.equals(await sceneShot(page)), 'slack.html: the cables are drawn at the end');
  console.log(`ok slack.html: cable 1 taut at frame ${tautFrame}, drawn slack at frame ${slackFrame}`);
  return opened;
}

async function main() {
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', headless: true,
                                          args: CHROMIUM_ARGS });
  try {
    for (const name of ['run.html', 'partial.html']) {
      const opened = await checkRun(browser, name);
      finish(name, opened);
      await opened.context.close();
    }
    const compare = await checkRun(browser, 'compare.html');
    const labels = await compare.page.evaluate(() => window.slungViewer.data.tracks.map((t) => t.label));
    assert.deepEqual(labels, ['simbody', 'kane'], 'compare.html: both plants overlaid');
    finish('compare.html', compare);
    await compare.context.close();
    const slack = await checkSlack(browser);
    finish('slack.html', slack);
    await slack.context.close();
    const campaign = await checkRun(browser, 'campaign.html');
    const runs = await campaign.page.evaluate(() => window.slungViewer.data.runs.length);
    assert.equal(runs, 3, 'campaign.html: every run of the summary is overlaid');
    const legend = await campaign.page.evaluate(() => document.getElementById('legend').textContent);
    assert.match(legend, /colour: payload\.mass_kg from 0\.3 .* to 0\.5/, 'campaign.html: legend');
    finish('campaign.html', campaign);
    await campaign.context.close();
  } finally {
    await browser.close();
  }
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
