// The station's page in headless Chromium (playwright-core driving /usr/bin/chromium) against
// the SIL rig: bicopter station --sil, which runs bicopter-sil on a pseudo-terminal.
//   node station_browser.js CASE      CASE: live | arming | params | degrees | motor_test |
//                                           cross_origin | page_loss | corrupted | replay |
//                                           measure | screenshots DIR
// Environment: BICOPTER_EXE, BICOPTER_SIL_EXE, STATION_RUN_DIR (a simulated 14 s run).
// Exit 0 when every check of the case holds; each failed check is printed.
'use strict';

const { chromium } = require('playwright-core');
const { spawn } = require('child_process');
const fs = require('fs');
const http = require('http');
const os = require('os');
const path = require('path');

const EXE = process.env.BICOPTER_EXE;
const SIL = process.env.BICOPTER_SIL_EXE;
// As the user would name it (relative), so the page shows no build machine's path.
const RUN_DIR = process.env.STATION_RUN_DIR && path.relative(process.cwd(), process.env.STATION_RUN_DIR);
let failures = 0;

function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures++;
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function until(what, fn, timeoutMs = 15000) {
  const end = Date.now() + timeoutMs;
  for (;;) {
    const v = await fn();
    if (v) return v;
    if (Date.now() > end) throw new Error('timed out waiting for ' + what);
    await sleep(50);
  }
}

// Starts `bicopter station ARGS --http-port 0` and reads its address and token.
async function startStation(args) {
  const proc = spawn(EXE, ['station', '--http-port', '0', '--sil-program', SIL, ...args],
                     { stdio: ['ignore', 'pipe', 'pipe'] });
  let out = '';
  const s = { proc, err: '' };
  proc.stdout.on('data', (d) => { out += d; });
  // Passed through, and kept: bicopter-sil's last line counts the frames its link dropped.
  proc.stderr.on('data', (d) => { s.err += d; process.stderr.write(d); });
  await until('the station to start', () => /token (\w+)/.test(out) && /http:\/\/\S+\//.test(out));
  s.url = out.match(/(http:\/\/\S+\/)/)[1];
  s.token = out.match(/token (\w+)/)[1];
  return s;
}

async function stopStation(s) {
  // 'close': the station has exited and its output (the SIL's last line too) has been read.
  const exited = new Promise((r) => s.proc.on('close', (code) => r(code)));
  s.proc.kill('SIGTERM');
  return exited;
}

async function browser() {
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'station-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: '/usr/bin/chromium', headless: true,
    viewport: { width: 1200, height: 1000 },
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
  const close = async () => { await context.close(); fs.rmSync(profile, { recursive: true, force: true }); };
  return { context, page: context.pages()[0] || await context.newPage(), close };
}

// Requests from outside the browser (Node), with the headers given.
function request(url, { method = 'GET', headers = {}, body = '' } = {}) {
  return new Promise((resolve, reject) => {
    const req = http.request(url, { method, headers }, (res) => {
      let text = '';
      res.on('data', (d) => { text += d; });
      res.on('end', () => resolve({ status: res.statusCode, text }));
    });
    req.on('error', reject);
    req.end(body);
  });
}

const counters = async (s) => JSON.parse((await request(s.url + 'api/counters')).text);
const pageState = (page) => page.evaluate(() => document.getElementById('state').textContent);
const message = (page) => page.evaluate(() => document.getElementById('message').textContent);
const median = (a) => { const b = [...a].sort((x, y) => x - y); return b[Math.floor(b.length / 2)]; };
const quantile = (a, q) => { const b = [...a].sort((x, y) => x - y); return b[Math.min(b.length - 1, Math.floor(q * b.length))]; };

async function openLive(args = []) {
  const s = await startStation(['--sil', ...args]);
  const b = await browser();
  await b.page.goto(s.url);
  await until('telemetry on the page', () => b.page.evaluate(() => window.station.drawn > 5));
  return { s, b };
}

const cases = {
  // The page loads and its plots advance at the telemetry rate (50 Hz at --sil-speed 1).
  async live() {
    const { s, b } = await openLive();
    const first = await b.page.evaluate(() => ({ seq: window.station.lastSeq, n: window.station.live.cols[0].length, t: performance.now(), x: window.station.live.angle.data[0].length }));
    await sleep(2000);
    const last = await b.page.evaluate(() => ({ seq: window.station.lastSeq, n: window.station.live.cols[0].length, t: performance.now(), x: window.station.live.angle.data[0].length }));
    const rate = 1000 * ((last.seq - first.seq) & 0xffff) / (last.t - first.t);
    check(rate > 35 && rate < 65, `frames reach the page at ${rate.toFixed(1)} Hz (telemetry: 50 Hz)`);
    check(last.x - first.x > 70, `the angle plot drew ${last.x - first.x} new points in 2 s`);
    check(last.x >= last.n - 60, 'the plot holds the received frames (up to a display frame behind)');
    const status = await pageState(b.page);
    check(status === 'disarmed', `the page shows the arming state (${status})`);
    const ctrl = await b.page.evaluate(() => document.getElementById('ctrl').textContent);
    check(ctrl === 'TSK', `the page names the law from the firmware's table (${ctrl})`);
    await b.close();
    check(await stopStation(s) === 0, 'the station stops with exit code 0 on SIGTERM');
  },

  // Arming needs the session token and the page's confirmation; a recording holds the flight.
  async arming() {
    const { s, b } = await openLive();
    const page = b.page;
    let dialogs = [], accept = true;
    page.on('dialog', (d) => { dialogs.push(d.message()); accept ? d.accept() : d.dismiss(); });
    await until('the parameter read on connect', () => page.evaluate(() => Object.keys(window.station.params).length > 0));
    await sleep(300);
    const before = await counters(s);
    await page.click('#arm');  // no token
    await until('a refusal', async () => /token is missing/.test(await message(page)));
    await page.fill('#token', '0'.repeat(32));
    await page.click('#arm');
    await until('a refusal', async () => /wrong session token/.test(await message(page)));
    check((await counters(s)).sent === before.sent, 'without the right token nothing reaches the rig');
    await page.fill('#token', s.token);
    accept = false;
    await page.click('#arm');  // the confirmation is dismissed
    await until('the page to give up', async () => /not sent: arm/.test(await message(page)));
    check(dialogs.length === 3 && /Arm the rig/.test(dialogs[2]), 'each arm asks for a confirmation');
    await sleep(300);
    const armAcks = await page.evaluate(() => window.station.acks.filter((a) => a.command === 1).length);
    check(armAcks === 0 && await pageState(page) === 'disarmed',
          'a dismissed confirmation sends nothing and leaves the rig disarmed');
    await page.click('#rec_start');
    await until('a recording', async () => /recording to/.test(await message(page)));
    accept = true;
    await page.click('#arm');
    await until('armed', async () => await pageState(page) === 'armed', 5000);
    check(true, 'with the token and the confirmation the firmware arms');
    const acks = await page.evaluate(() => window.station.acks.filter((a) => a.command === 1));
    check(acks.length === 1 && acks[0].result === 0, 'the firmware acknowledged one arm with ok');
    await sleep(500);
    await page.click('#disarm');
    await until('disarmed', async () => await pageState(page) === 'disarmed', 5000);
    await page.click('#rec_stop');
    const saved = await until('the recording', async () => (await message(page)).match(/saved (\S+) \((\d+) rows\)/));
    const rows = fs.readFileSync(saved[1], 'utf8').trim().split('\n');
    check(rows[0].startsWith('host_time_s,time_s,seq,ref_deg,theta_est_deg'), 'the recording has named columns, time first');
    check(rows.length - 1 === +saved[2] && rows.length > 20, `the recording holds ${rows.length - 1} rows`);
    check(rows.some((r) => r.split(',')[10] === '1'), 'the recording shows the armed state');
    fs.rmSync(saved[1]);
    await b.close();
    await stopStation(s);
  },

  // The parameter panel shows what the firmware holds: read on connect, and again after each
  // write, so a refused value leaves the rig's value on the page and a taken one shows.
  async params() {
    const { s, b } = await openLive();
    const page = b.page;
    page.on('dialog', (d) => d.accept());
    const table = await page.evaluate(() => window.station.info.params.length);
    await until('the read on connect', () => page.evaluate((n) => Object.keys(window.station.params).length === n, table));
    check(true, `the page read all ${table} parameters on connect, without the token`);
    const kp = page.locator('#params tr', { hasText: 'kp' }).first();
    const onRig = () => kp.locator('.rig').textContent();
    check(await onRig() === '6', `kp on the rig: ${await onRig()} (the firmware's default)`);
    await page.fill('#token', s.token);
    const setAcks = () => page.evaluate(() => window.station.acks.filter((a) => a.command === 8).map((a) => a.result));
    const gets = () => page.evaluate(() => window.station.acks.filter((a) => a.command === 10).length);
    await page.click('#params_panel summary');
    await kp.locator('input').fill('200');
    let before = await gets();
    await kp.locator('button').click();
    await until('the refusal and the read after it', async () => (await setAcks()).length === 1 && await gets() >= before + table);
    check((await setAcks())[0] === 5 && await onRig() === '6', `set kp 200 is refused (out of range) and the rig still holds ${await onRig()}`);
    check(await kp.locator('input').inputValue() === '6', 'the edit field shows the rig\'s value again');
    await kp.locator('input').fill('12.5');
    before = await gets();
    await kp.locator('button').click();
    await until('the acceptance and the read after it', async () => (await setAcks()).length === 2 && await gets() >= before + table);
    check((await setAcks())[1] === 0, 'set kp 12.5 is taken');
    check(await onRig() === '12.5' && await page.evaluate(() => window.station.params.kp) === 12.5, `the rig holds kp = ${await onRig()}, read back after the write`);
    const crossRead = await request(s.url + 'api/params/read', { method: 'POST', headers: { Origin: 'http://evil.example' } });
    check(crossRead.status === 403, `a parameter read from another origin is refused (${crossRead.status})`);
    await b.close();
    await stopStation(s);
  },

  // The TSK law's firing degrees reach the page and are drawn, one row per rule.
  async degrees() {
    const { s, b } = await openLive();
    const page = b.page;
    await until('drawn degrees', () => page.evaluate(() => window.station.degrees.drawn > 20));
    const got = await page.evaluate(() => {
      const d = window.station.degrees, strip = document.getElementById('degrees');
      const ctx = strip.getContext('2d');
      // Read in one task with the column last painted (a newer frame may have arrived since).
      const rowH = strip.height / d.painted.length;
      const col = strip.width - 1;  // the newest column
      const ink = d.painted.map((_, r) => 255 - ctx.getImageData(col, Math.floor((r + 0.5) * rowH), 1, 1).data[0]);
      return { frames: d.frames, last: d.painted, ink };
    });
    const sum = got.last.reduce((a, v) => a + v, 0);
    check(got.last.length === 15, `degrees of ${got.last.length} rules`);
    check(Math.abs(sum - 1) < 0.01, `they sum to ${sum.toFixed(3)} (the partition of unity)`);
    check(got.last.filter((v) => v > 0).length <= 2, 'at most two neighbouring rules fire');
    const ink = got.ink.map((v, r) => Math.abs(v - Math.round(255 * got.last[r])) <= 3);
    check(ink.every(Boolean), `the newest column of the strip is the degrees (ink ${got.ink.join(' ')})`);
    const c = await counters(s);
    await b.close();
    await stopStation(s);
    // A loaded host can fall behind the SIL link, which then drops whole frames as a full UART
    // would; every degree frame the station misses must be one the link dropped.
    const dropped = +((s.err.match(/dropped (\d+)/) || [])[1]);
    check(Number.isInteger(dropped) && c.lost_degrees <= dropped && (dropped > 0 || c.lost_degrees === 0),
          `no degree frame was lost beyond the ${dropped} frames the link dropped (${c.lost_degrees} missing)`);
  },

  // The motor test spins one motor only with the token and the confirmation, and stops by
  // itself; from another origin it is refused. (In the SIL one rotor against an idle one tips
  // the bar past the angle limit in under 0.5 s, so the test is short.)
  async motor_test() {
    const { s, b } = await openLive();
    const page = b.page;
    let dialogs = [], accept = true;
    page.on('dialog', (d) => { dialogs.push(d.message()); accept ? d.accept() : d.dismiss(); });
    const motorAcks = () => page.evaluate(() => window.station.acks.filter((a) => a.command === 11));
    await page.fill('#mt_pct', '20');
    await page.fill('#mt_s', '0.3');
    await page.selectOption('#mt_motor', '2');
    await page.click('#motor_test');  // no token
    await until('a refusal', async () => /token is missing/.test(await message(page)));
    await page.fill('#token', '0'.repeat(32));
    await page.click('#motor_test');
    await until('a refusal', async () => /wrong session token/.test(await message(page)));
    await page.fill('#token', s.token);
    accept = false;
    await page.click('#motor_test');
    await until('the page to give up', async () => /not sent: motor/.test(await message(page)));
    check(dialogs.length === 3 && /Spin motor 2/.test(dialogs[2]), 'the motor test asks for a confirmation');
    await sleep(300);
    check((await motorAcks()).length === 0, 'without the token or the confirmation nothing reaches the rig');
    const events = [];
    const stream = http.get(s.url + 'api/events', (res) => res.on('data', (d) => {
      for (const m of String(d).matchAll(/^data: (.*)$/gm)) events.push([Date.now(), JSON.parse(m[1])]);
    }));
    await sleep(200);
    accept = true;
    await page.click('#motor_test');
    await until('the acknowledgement', async () => (await motorAcks()).length === 1);
    check((await motorAcks())[0].result === 0, 'with the token and the confirmation the firmware takes "motor 2 20 0.3"');
    const spin = await until('the spin', () => events.find(([, e]) => e.type === 't' && (e.flags & 128)), 3000);
    check(spin[1].p1 === 1000 && spin[1].p2 === 1276 && spin[1].state === 0,
          `motor 2 at ${spin[1].p2} us (1300 + (20 - 50) % x 0.8), motor 1 at ${spin[1].p1} us, disarmed`);
    const end = await until('the end', () => events.find(([t, e]) => t > spin[0] && e.type === 't' && !(e.flags & 128)), 4000);
    const ran = events.filter(([, e]) => e.type === 't' && (e.flags & 128)).length;
    check(end[1].p2 === 1000 && end[1].fault === 0 && ran >= 14 && ran <= 16, `it stops by itself after ${ran} frames (0.3 s at 50 Hz), no failsafe`);
    const evil = await request(s.url + 'api/command', { method: 'POST', body: 'motor 1 10 1', headers: { Origin: 'http://evil.example', 'X-Station-Token': s.token } });
    check(evil.status === 403, `a motor test from another origin is refused (${evil.status})`);
    await sleep(300);
    check((await motorAcks()).length === 1, 'it reached nothing');
    stream.destroy();
    await b.close();
    await stopStation(s);
  },

  // The identification manoeuvre starts only with the token and the confirmation, on the
  // armed rig; the stream carries its excitation and the page shows how it ended.
  async ident() {
    const { s, b } = await openLive();
    const page = b.page;
    let dialogs = [], accept = true;
    page.on('dialog', (d) => { dialogs.push(d.message()); accept ? d.accept() : d.dismiss(); });
    const identAcks = () => page.evaluate(() => window.station.acks.filter((a) => a.command === 12));
    await page.fill('#token', s.token);
    await page.click('#arm');
    await until('armed', async () => await pageState(page) === 'armed', 5000);
    await page.selectOption('#id_signal', 'prbs');
    await page.fill('#id_pct', '4');
    await page.fill('#id_s', '1');
    accept = false;
    await page.click('#ident');
    await until('the page to give up', async () => /not sent: ident/.test(await message(page)));
    check(/Start "ident prbs 4 1"/.test(dialogs[dialogs.length - 1]), 'the manoeuvre asks for a confirmation');
    await sleep(300);
    check((await identAcks()).length === 0, 'a dismissed confirmation sends nothing');
    const events = [];
    const stream = http.get(s.url + 'api/events', (res) => res.on('data', (d) => {
      for (const m of String(d).matchAll(/^data: (.*)$/gm)) events.push(JSON.parse(m[1]));
    }));
    await sleep(200);
    accept = true;
    await page.click('#ident');
    await until('the acknowledgement', async () => (await identAcks()).length === 1);
    check((await identAcks())[0].result === 0, 'with the token and the confirmation the firmware starts "ident prbs 4 1"');
    await until('the end', () => events.find((e) => e.type === 't' && e.ident === 2), 5000);
    const running = events.filter((e) => e.type === 't' && e.ident === 1);
    check(running.length >= 45 && running.length <= 50 && running.every((e) => Math.abs(e.exc) === 4 && e.ident_signal === 1 && e.state === 1),
          `${running.length} frames of ±4 % PRBS while armed (1 s at 50 Hz)`);
    await until('the page to show the end', async () => /PRBS done/.test(await page.textContent('#ident_status')));
    check(true, 'the page shows the manoeuvre done');
    const evil = await request(s.url + 'api/command', { method: 'POST', body: 'ident chirp 5 5', headers: { Origin: 'http://evil.example', 'X-Station-Token': s.token } });
    check(evil.status === 403, `a manoeuvre from another origin is refused (${evil.status})`);
    await page.click('#disarm');
    await until('disarmed', async () => await pageState(page) === 'disarmed', 5000);
    stream.destroy();
    await b.close();
    await stopStation(s);
  },

  // A page on another origin cannot drive the rig, even with the token; nor can a rebound name.
  async cross_origin() {
    const { s, b } = await openLive();
    const evil = http.createServer((req, res) => { res.setHeader('Content-Type', 'text/html'); res.end('<p>elsewhere</p>'); });
    await new Promise((r) => evil.listen(0, '127.0.0.1', r));
    const other = b.context.pages()[0] === b.page ? await b.context.newPage() : b.page;
    await other.goto(`http://127.0.0.1:${evil.address().port}/`);
    await until('the parameter read on connect', () => b.page.evaluate(() => Object.keys(window.station.params).length > 0));
    await sleep(300);
    const before = await counters(s);
    const simple = await other.evaluate(async (u) => {
      try {
        for (const body of ['arm', 'motor 1 10 1']) await fetch(u + 'api/command', { method: 'POST', mode: 'no-cors', body });
        await fetch(u + 'api/params/read', { method: 'POST', mode: 'no-cors' });
        return 'sent';
      } catch (e) { return 'blocked'; }
    }, s.url);
    const withToken = await other.evaluate(async ([u, t]) => {
      try { const r = await fetch(u + 'api/command', { method: 'POST', body: 'arm', headers: { 'X-Station-Token': t } }); return 'answered ' + r.status; } catch (e) { return 'blocked'; }
    }, [s.url, s.token]);
    check(withToken === 'blocked', `a cross-origin request with the token is blocked (${withToken})`);
    const direct = await request(s.url + 'api/command', { method: 'POST', body: 'arm', headers: { Origin: 'http://evil.example', 'X-Station-Token': s.token } });
    check(direct.status === 403, `a forged Origin is refused (${direct.status}: ${direct.text})`);
    const rebound = await request(s.url + 'api/info', { headers: { Host: 'evil.example' } });
    check(rebound.status === 403, `a foreign Host name is refused (${rebound.status})`);
    await sleep(300);
    const c = await counters(s);
    check(c.sent === before.sent && c.acks === before.acks, `nothing was sent to the rig (${simple} no-cors POSTs of arm, a motor test and a parameter read; sent ${before.sent} -> ${c.sent}, the page's own read)`);
    check(await pageState(b.page) === 'disarmed', 'the rig stays disarmed');
    evil.close();
    await b.close();
    await stopStation(s);
  },

  // When the page is gone, its heartbeats stop and the firmware's link timeout (0.5 s) stops
  // the running trajectory: the station sends nothing on the page's behalf.
  async page_loss() {
    const { s, b } = await openLive();
    const page = b.page;
    page.on('dialog', (d) => d.accept());
    await page.fill('#token', s.token);
    await page.click('#arm');
    await until('armed', async () => await pageState(page) === 'armed', 5000);
    await page.fill('#tf', '20');
    await page.click('#traj');
    await until('the move', () => page.evaluate(() => window.station.acks.some((a) => a.command === 9 && a.result === 0)), 5000);
    await sleep(1000);
    check(await pageState(page) === 'armed', 'the heartbeats of the page keep the move running for 1 s');
    const events = [];
    const stream = http.get(s.url + 'api/events', (res) => res.on('data', (d) => {
      for (const m of String(d).matchAll(/^data: (.*)$/gm)) events.push([Date.now(), JSON.parse(m[1])]);
    }));
    await sleep(200);
    const closed = Date.now();
    const sentBefore = (await counters(s)).sent;
    await page.close();
    const fault = await until('the failsafe', () => events.find(([, e]) => e.type === 't' && e.state === 2), 5000);
    const after = (fault[0] - closed) / 1000;
    check(fault[1].fault === 5, `the firmware reports a link timeout (fault ${fault[1].fault})`);
    check(after > 0.3 && after < 2.0, `${after.toFixed(2)} s after the page closed (link_timeout_s = 0.5)`);
    check(fault[1].p1 === 1000 && fault[1].p2 === 1000, 'both pulses at 1000 us');
    await sleep(500);
    check((await counters(s)).sent <= sentBefore + 1, 'no heartbeat after the page closed');
    stream.destroy();
    await b.close();
    await stopStation(s);
  },

  // Corrupted frames (one bit flipped in every 7th) show in the page's counters.
  async corrupted() {
    const { s, b } = await openLive(['--sil-corrupt', '7']);
    await sleep(1500);
    const shown = await b.page.evaluate(() => ['frames', 'bad_crc', 'bad_length', 'unknown_type', 'lost', 'lost_degrees'].map((k) => +document.getElementById(k).textContent));
    const [frames, badCrc, badLength, unknownType, lost, lostDegrees] = shown;
    const replies = 2 * (await b.page.evaluate(() => window.station.info.params.length));
    check(badCrc + badLength + unknownType > 5, `the page counts ${badCrc} bad CRC, ${badLength} bad length, ${unknownType} unknown type`);
    // Every rejected frame is a lost telemetry or rule-degrees frame, or one of the replies (a
    // value and an ack per parameter) to the parameter read on connect, of which one in seven
    // is hit.
    check(lost + lostDegrees >= badCrc + badLength + unknownType - 3 - Math.ceil(replies / 7) - 1 && lost > 0 && lostDegrees > 0,
          `the page counts the frames lost to them (${lost} telemetry, ${lostDegrees} degrees)`);
    check(frames > 50, `good frames still flow (${frames})`);
    const c = await counters(s);
    check(c.bad_crc >= badCrc, 'the station agrees');
    await b.close();
    await stopStation(s);
  },

  // Replaying a simulated run draws its trace; a second trace overlays it.
  async replay() {
    const s = await startStation([RUN_DIR]);
    const b = await browser();
    await b.page.goto(s.url);
    await b.page.click('button.run');
    await until('the replay', () => b.page.evaluate(() => window.station.replay.ms !== null));
    const csv = fs.readFileSync(path.join(RUN_DIR, 'trace.csv'), 'utf8').trim().split('\n');
    const head = csv[0].split(','), last = csv[csv.length - 1].split(',');
    const drawn = await b.page.evaluate(() => window.station.replay);
    check(drawn.traces === 1 && drawn.points === (csv.length - 1) * 5, `the replay drew ${drawn.points} points of ${csv.length - 1} rows`);
    const plotted = await b.page.evaluate(() => { const c = window.station.replayCharts[0]; return [c.data[0].length, c.data[0][c.data[0].length - 1], c.data[3][c.data[0].length - 1]]; });
    check(plotted[0] === csv.length - 1 && Math.abs(plotted[1] - +last[0]) < 1e-9, `its time axis ends at ${plotted[1]} s`);
    check(Math.abs(plotted[2] - +last[head.indexOf('theta_est_deg')]) < 1e-9, 'its estimate matches the file');
    await b.page.setInputFiles('#file', path.join(RUN_DIR, 'trace.csv'));
    await until('the overlay', () => b.page.evaluate(() => window.station.replay.traces === 2));
    check(true, 'a second trace overlays the first');
    console.log(`replay of ${head.length} columns x ${csv.length - 1} rows: ${drawn.ms.toFixed(1)} ms`);
    await b.close();
    await stopStation(s);
  },

  // Figures for the docs: latency at 50 Hz over 10 s, replay time of the 14 s run (5 times).
  async measure() {
    const { s, b } = await openLive();
    await b.page.evaluate(() => { window.station.latencies.length = 0; window.station.rates.length = 0; });
    await sleep(10000);
    const lat = await b.page.evaluate(() => window.station.latencies);
    const rates = await b.page.evaluate(() => window.station.rates);
    console.log(`latency (station read -> plot drawn), ${lat.length} draws: median ${median(lat).toFixed(1)} ms, p95 ${quantile(lat, 0.95).toFixed(1)} ms, max ${Math.max(...lat).toFixed(1)} ms`);
    console.log(`page rate: median ${median(rates).toFixed(1)} Hz over ${rates.length} windows of 50 frames`);
    const rtt = [];
    await b.page.fill('#token', s.token);
    for (let i = 0; i < 20; i++) {
      rtt.push(await b.page.evaluate(async (t) => {
        const n = window.station.acks.length, t0 = performance.now();
        await fetch('/api/command', { method: 'POST', body: 'stop', headers: { 'X-Station-Token': t } });
        while (!window.station.acks.slice(n).some((a) => a.command === 3)) await new Promise((r) => setTimeout(r, 1));
        return performance.now() - t0;
      }, s.token));
    }
    console.log(`command round trip (page -> firmware -> ack on the page), 20 x stop: median ${median(rtt).toFixed(1)} ms, max ${Math.max(...rtt).toFixed(1)} ms`);
    await b.close();
    await stopStation(s);
    const r = await startStation([RUN_DIR]);
    const c = await browser();
    await c.page.goto(r.url);
    const times = [];
    for (let i = 0; i < 5; i++) {
      await c.page.click('#clear');
      await c.page.evaluate(() => { window.station.replay.ms = null; });
      await c.page.click('button.run');
      times.push(await until('the replay', () => c.page.evaluate(() => window.station.replay.ms)));
    }
    console.log(`replay of the 14 s run: median ${median(times).toFixed(1)} ms, max ${Math.max(...times).toFixed(1)} ms (5 runs)`);
    await c.close();
    await stopStation(r);
  },

  // docs/figures/station.png (live, armed, a move) and station_replay.png.
  async screenshots(dir) {
    const { s, b } = await openLive();
    const page = b.page;
    page.on('dialog', (d) => d.accept());
    await page.fill('#token', s.token);
    await page.click('#rec_start');
    await page.click('#arm');
    await until('armed', async () => await pageState(page) === 'armed', 5000);
    await sleep(1000);
    await page.click('#traj');
    await sleep(8000);
    await page.screenshot({ path: path.join(dir, 'station.png'), fullPage: false });
    await page.click('#disarm');
    await page.click('#rec_stop');
    const saved = await until('the recording', async () => (await message(page)).match(/saved (\S+) \(/));
    await b.close();
    await stopStation(s);
    const r = await startStation([RUN_DIR]);
    const c = await browser();
    await c.page.goto(r.url);
    await c.page.click('button.run');
    await c.page.setInputFiles('#file', saved[1]);
    await until('the overlay', () => c.page.evaluate(() => window.station.replay.traces === 2));
    await sleep(300);
    await c.page.screenshot({ path: path.join(dir, 'station_replay.png'), fullPage: true });
    await c.close();
    await stopStation(r);
    fs.rmSync(saved[1]);
  },
};

(async () => {
  const name = process.argv[2];
  if (!cases[name]) { console.error('unknown case ' + name); process.exit(2); }
  const guard = setTimeout(() => { console.error('FAIL timed out'); process.exit(1); }, 60000);
  try {
    await cases[name](process.argv[3]);
  } catch (e) {
    console.error('FAIL ' + (e.stack || e));
    failures++;
  }
  clearTimeout(guard);
  process.exit(failures ? 1 : 0);
})();
