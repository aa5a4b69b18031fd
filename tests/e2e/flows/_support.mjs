// Shared steps of the e2e flows (not a flow itself: the runner runs NN-*.mjs only).
import { writeFileSync } from 'node:fs';
import LZString from 'lz-string';
export const timeout_ms = 30000;

// A fresh context and page that records page errors and console errors.
export async function openPage(browser, baseUrl, { width = 1280, height = 800, url = baseUrl } = {}) {
  const context = await browser.newContext({ viewport: { width, height } });
  const page = await context.newPage();
  const problems = [];
  page.on('pageerror', (error) => problems.push(error.message));
  page.on('console', (message) => {
    if (message.type() === 'error') problems.push(message.text());
  });
  await page.goto(url);
  return { context, page, problems };
}

export async function statusText(page) {
  return (await page.getByTestId('run-status').textContent()) ?? '';
}

// Waits for the status to match (a refusal's error comes after the run the
// reload or the edit started: read at once, it was "running… simulate" on
// a loaded machine) and returns it.
export async function waitStatus(page, pattern, timeout = 15000) {
  await page.waitForFunction((source) => new RegExp(source).test(document.querySelector('[data-testid="run-status"]')?.textContent ?? ''), pattern.source, { timeout });
  return statusText(page);
}

// The upload log's text.
export async function logText(page) {
  return (await page.getByTestId('upload-log').textContent()) ?? '';
}

// Waits for the upload log to match, and returns it.
export async function logMatching(page, pattern, timeout = 15000) {
  await page.waitForFunction((source) => new RegExp(source).test(document.querySelector('[data-testid="upload-log"]')?.textContent ?? ''), pattern.source, { timeout });
  return logText(page);
}

export async function runCount(page) {
  return Number((await page.getByTestId('run-status').getAttribute('data-run-count')) ?? '0');
}

// Waits for the first finished run (or an error) and returns the status text.
export async function waitReady(page) {
  await page.waitForFunction(
    () => /^(ready|error)/.test(document.querySelector('[data-testid="run-status"]')?.textContent ?? ''),
    undefined,
    { timeout: timeout_ms },
  );
  return statusText(page);
}

// Waits until data-run-count exceeds `after` and returns the status text.
export async function waitRunAfter(page, after) {
  await page.waitForFunction(
    (n) => {
      const status = document.querySelector('[data-testid="run-status"]');
      return Number(status?.getAttribute('data-run-count') ?? '0') > n || /^error/.test(status?.textContent ?? '');
    },
    after,
    { timeout: timeout_ms },
  );
  return statusText(page);
}

// Waits for the next counted run only (ready, or refused by the page), for a
// change made while the status already shows an error, which waitRunAfter
// would take as its outcome at once.
export async function waitCountedRun(page, after) {
  await page.waitForFunction(
    (n) => Number(document.querySelector('[data-testid="run-status"]')?.getAttribute('data-run-count') ?? '0') > n,
    after,
    { timeout: timeout_ms },
  );
  return statusText(page);
}

// Types a value into an input, commits it with Enter and returns the status
// of the run it starts. From an error shown, the next counted run:
// waitRunAfter would take the error already there as the outcome (clean-clone
// CI once read the refusal before a valid value's run).
export async function commitValue(page, input, value) {
  const count = await runCount(page);
  const fromError = /^error/.test(await statusText(page));
  await input.fill(value);
  await input.press('Enter');
  return fromError ? waitCountedRun(page, count) : waitRunAfter(page, count);
}

// Types text the page cannot read as a number into an input, commits it,
// and returns the status once it names the refusal.
export async function refuseText(page, input, text) {
  await input.fill(text);
  await input.press('Enter');
  return waitStatus(page, /^error: .*not a number/);
}

// Writes a field log from another day than the default scenario's (2022-08-22,
// on the pad from 14:00 and climbing from 14:05 UTC) at `path`: its upload
// offers "Fly at its release time".
export function writeOtherDayLog(path) {
  const rows = ['time_utc,altitude_m'];
  for (let i = 0; i <= 60; ++i) {
    const t = new Date(Date.UTC(2022, 7, 22, 14, 0, 0) + i * 30000).toISOString().replace('.000', '');
    rows.push(`${t},${i <= 10 ? 1560 : 1560 + 150 * (i - 10)}`);
  }
  writeFileSync(path, `${rows.join('\n')}\n`);
}

export async function rmse(page) {
  const text = (await page.getByTestId('metric-rmse-altitude').textContent()) ?? '';
  return Number(text);
}

export function assertNoProblems(assert, problems) {
  assert.deepEqual(problems, [], `the page reported: ${problems.join('; ')}`);
}

// A browser context whose pages are opened at a URL and waited on until
// ready; page errors are collected in `problems`. With refuseClipboard, the
// clipboard refuses every write (as a browser without the permission does).
export async function contextWithPages(browser, { refuseClipboard = false } = {}) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  if (refuseClipboard)
    await context.addInitScript(() => {
      Object.defineProperty(navigator, 'clipboard', { value: { writeText: () => Promise.reject(new DOMException('Write permission denied.', 'NotAllowedError')) } });
    });
  const problems = [];
  const open = async (url) => {
    const page = await context.newPage();
    page.on('pageerror', (error) => problems.push(error.message));
    await page.goto(url);
    await waitReady(page);
    return page;
  };
  return { context, problems, open };
}

// Share link's note, once a refusing clipboard has answered (a moment later).
export async function shareNoteAfterRefusal(page) {
  await page.getByTestId('share-link').click();
  await page.waitForFunction(() => /Copy the link from the field/.test(document.querySelector('[data-testid="share-note"]')?.textContent ?? ''), undefined, { timeout: 5000 });
  return (await page.getByTestId('share-note').textContent()) ?? '';
}

// A refused text fixed with a valid value: the flight runs, and a reload
// shows that value, no message and nothing put back (flows 61 and 63).
export async function assertFixedSurvivesReload(page, assert, input, error, value) {
  await input.fill(value);
  await input.press('Enter');
  await page.waitForFunction(() => /^ready/.test(document.querySelector('[data-testid="run-status"]')?.textContent ?? ''));
  await page.reload();
  await waitReady(page);
  assert.equal(await input.inputValue(), value);
  assert.equal(await error.textContent(), '');
  assert.equal(await page.getByTestId('typed-restored').count(), 0);
}

// Uploads a measured flight and waits for the run it starts.
export async function uploadMeasured(page, file) {
  const count = await runCount(page);
  await page.getByTestId('measured-upload').setInputFiles(file);
  await waitRunAfter(page, count);
}

// The scenario the page's share link (its URL's #v1= hash) carries.
export async function hashScenario(page) {
  return JSON.parse(LZString.decompressFromEncodedURIComponent((await page.evaluate(() => location.hash)).replace(/^#v1=/, ''))).scenario;
}
