// The station's page: live telemetry (Server-Sent Events from /api/events), commands (POST with
// the session token, confirmed on the page), and replay of trace.csv files. No network but the
// station itself. window.station exposes the counters the tests read.
'use strict';

const STATES = ['disarmed', 'armed', 'failsafe', 'calibrating'];
const FAULTS = ['none', 'angle limit', 'IMU read error', 'IMU implausible', 'loop overrun',
                'link timeout', 'controller fault', 'estimate not finite', 'link lost (landed)'];
const IMU = ['ok', 'read error', 'non-finite', '|a| out of band', 'saturated', 'stuck'];
// The firmware's laws come from its own table (/api/info's controllers, fw::kControllerNames).
function controllerLabel(ctrl) {
  const known = ((station.info && station.info.controllers) || []).find((c) => c.ctrl === ctrl);
  return known ? known.label : 'controller ' + ctrl;
}
const FLAGS = ['move', 'calibration loaded', 'ESC calibration', 'IMU ready', 'gyro cal',
               'level cal', 'landing', 'motor test'];
const COMMANDS = ['(not understood)', 'arm', 'disarm', 'stop', 'ping', 'cal gyro', 'cal level',
                  'cal esc', 'set', 'traj', 'get', 'motor', 'ident'];
const IDENT = ['none yet', 'running', 'done', 'stopped', 'ended: angle band', 'ended: rate limit',
               'ended: failsafe', 'ended: link silent', 'ended: disarmed'];
const SIGNALS = ['steps', 'PRBS', 'chirp'];
const QUIET_ACKS = [4, 10];  // ping and get: not news for the message line
const PARSE_ERRORS = ['ok', 'line too long', 'non-printable byte', 'no checksum', 'bad checksum',
                      'unknown command', 'bad arguments'];
const WINDOW_S = 20;      // seconds of live history shown
const STRIP_COLUMNS = 500; // firing-degree columns shown: 10 s at 50 Hz
const HEARTBEAT_MS = 200; // the page's keep-alive, forwarded to the firmware as `ping`

const $ = (id) => document.getElementById(id);
const station = window.station = {
  events: 0, drawn: 0, lastSeq: null, latencies: [], rates: [], acks: [],
  replay: { ms: null, points: 0, traces: 0 }, live: null,
  degrees: { frames: 0, drawn: 0, last: null, painted: null }, params: {},
};

function say(text) { $('message').textContent = text; }

function chart(el, title, yLabel, series, height) {
  return new uPlot({
    title, width: Math.max(600, el.clientWidth || 900), height: height || 220,
    scales: { x: { time: false } },
    axes: [{ label: 's' }, { label: yLabel }],
    series: [{ label: 't (s)' }].concat(series),
  }, [[]].concat(series.map(() => [])), el);
}

const COLORS = ['#222', '#d62728', '#1f77b4', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b',
                '#e377c2', '#17becf', '#bcbd22'];
const line = (label, i, extra) => Object.assign({ label, stroke: COLORS[i % COLORS.length],
                                                  width: 1.5, spanGaps: true }, extra || {});

// --- commands ------------------------------------------------------------------------------
async function post(path, body) {
  const res = await fetch(path, {
    method: 'POST', body: body || '',
    headers: { 'X-Station-Token': $('token').value.trim(), 'Content-Type': 'text/plain' },
  });
  let reply = {};
  try { reply = await res.json(); } catch (e) { /* no body */ }
  return { ok: res.ok, status: res.status, reply };
}

// Posts a command line and says what happened. The firmware's ack can arrive on the stream
// before the POST's reply does: then the ack is the newer news and "sent" must not cover it.
async function send(body) {
  const acksBefore = station.acks.length;
  const r = await post('/api/command', body);
  if (!r.ok) say(r.reply.error || 'refused (' + r.status + ')');
  else if (station.acks.length === acksBefore) say('sent: ' + body);
  return r;
}

async function command(body, confirmText) {
  if (confirmText && !window.confirm(confirmText)) { say('not sent: ' + body); return; }
  await send(body);
}

let heartbeat = null;
function keepAlive(source) {
  // Heartbeats only while this page holds the stream: when the page or its stream is gone,
  // no ping reaches the firmware and its link timeout stops a running trajectory.
  clearInterval(heartbeat);
  heartbeat = setInterval(async () => {
    if (source.readyState !== EventSource.OPEN || !$('token').value.trim()) return;
    const r = await post('/api/alive');
    if (r.status === 401 || r.status === 403) say(r.reply.error || 'heartbeat refused');
  }, HEARTBEAT_MS);
}

// --- live ----------------------------------------------------------------------------------
function startLive(info) {
  $('live').hidden = false;
  $('source').textContent = info.source + (info.writable ? '' : ' (read only)');
  const angle = chart($('angle_plot'), 'angle', '°',
                      [line('reference', 0), line('estimate', 1), line('rate /10', 2)]);
  const rotor = chart($('rotor_plot'), 'rotor commands', '%', [line('u1', 1), line('u2', 2)]);
  const cols = [[], [], [], [], [], []];  // t, ref, est, rate/10, u1, u2
  let dirty = false, newestRx = 0, rateStart = null, rateFrames = 0;
  station.live = { cols, angle, rotor };
  const strip = degreeStrip($('degrees'));

  const source = new EventSource('/api/events');
  source.onmessage = (m) => {
    const e = JSON.parse(m.data);
    station.events++;
    if (e.type === 't') {
      station.lastSeq = e.seq;
      if (cols[0].length && e.t < cols[0][cols[0].length - 1]) cols.forEach((c) => c.length = 0);
      [e.t, e.ref, e.est, e.rate / 10, e.u1, e.u2].forEach((v, i) => cols[i].push(v));
      while (cols[0][0] < e.t - WINDOW_S) cols.forEach((c) => c.shift());
      newestRx = e.rx_ms; dirty = true;
      const now = performance.now();
      if (rateStart === null) rateStart = now;
      if (++rateFrames >= 50) {
        station.rates.push(1000 * rateFrames / (now - rateStart));
        $('rate').textContent = station.rates[station.rates.length - 1].toFixed(1) + ' Hz';
        rateStart = now; rateFrames = 0;
      }
      showStatus(e);
    } else if (e.type === 'deg') {
      strip.push(e.d);
      station.degrees.frames++;
      station.degrees.last = e.d;
    } else if (e.type === 'param') {
      showParam(e);
    } else if (e.type === 'ack') {
      station.acks.push(e);
      if (!QUIET_ACKS.includes(e.command)) {
        const result = e.result >= 100 ? 'rejected: ' + PARSE_ERRORS[e.result - 100] : e.text;
        say('firmware: ' + (COMMANDS[e.command] || 'command') + ': ' + result);
      }
      $('rejected_cmds').textContent = e.rejected_cmds;
    } else if (e.type === 'closed') {
      say('the rig closed the link');
    }
  };
  source.onerror = () => say('telemetry stream lost; reconnecting');
  // Read the rig's parameters each time the stream (re)connects: the answers come on it.
  source.onopen = () => { if (info.writable) readParams(); };
  keepAlive(source);

  // Draw once per display frame; the latency is from the station reading the frame off the
  // link to the plot holding it on screen.
  const draw = () => {
    if (dirty) {
      angle.setData([cols[0], cols[1], cols[2], cols[3]]);
      rotor.setData([cols[0], cols[4], cols[5]]);
      dirty = false;
      station.drawn++;
      const lat = performance.timeOrigin + performance.now() - newestRx;
      station.latencies.push(lat);
      if (station.latencies.length > 2000) station.latencies.shift();
      $('latency').textContent = lat.toFixed(1) + ' ms';
    }
    strip.draw();
    requestAnimationFrame(draw);
  };
  requestAnimationFrame(draw);

  $('arm').onclick = () => command('arm', 'Arm the rig? The rotors will spin.');
  $('disarm').onclick = () => command('disarm');
  $('stop').onclick = () => command('stop');
  $('traj').onclick = () => {
    const body = `traj ${$('th0').value.trim()} ${$('thf').value.trim()} ${$('tf').value.trim()}`;
    command(body, `Launch "${body}" on the rig?`);
  };
  $('motor_test').onclick = () => {
    const body = `motor ${$('mt_motor').value} ${$('mt_pct').value.trim()} ${$('mt_s').value.trim()}`;
    command(body, `Spin motor ${$('mt_motor').value} ("${body}")? Keep clear of the rotor.`);
  };
  $('ident').onclick = () => {
    const body = `ident ${$('id_signal').value} ${$('id_pct').value.trim()} ${$('id_s').value.trim()}`;
    command(body, `Start "${body}" on the rig? The rotors excite the bar around the angle it holds.`);
  };
  $('rec_start').onclick = async () => {
    const r = await post('/api/record/start');
    say(r.ok ? 'recording to ' + r.reply.recording : (r.reply.error || 'refused'));
    if (r.ok) { $('rec_start').disabled = true; $('rec_stop').disabled = false; }
  };
  $('rec_stop').onclick = async () => {
    const r = await post('/api/record/stop');
    say(r.ok ? `saved ${r.reply.saved} (${r.reply.rows} rows)` : (r.reply.error || 'refused'));
    if (r.ok) { $('rec_start').disabled = false; $('rec_stop').disabled = true; }
  };
  paramPanel(info.params);
}

// The firing degrees as a heat strip: one row per rule (rule 1 on top), one column per frame,
// white 0 to black 1. Columns arrive with the frames and are painted once per display frame.
function degreeStrip(canvas) {
  const ctx = canvas.getContext('2d');
  const columns = [];
  let dirty = false, rules = 0;
  return {
    push(d) {
      columns.push(d);
      if (columns.length > STRIP_COLUMNS) columns.shift();
      if (d.length !== rules) labels(rules = d.length);
      dirty = true;
    },
    draw() {
      if (!dirty || !rules) return;
      dirty = false;
      const rowH = Math.floor(canvas.height / rules);
      const img = ctx.createImageData(STRIP_COLUMNS, rules * rowH);
      const x0 = STRIP_COLUMNS - columns.length;
      columns.forEach((d, c) => {
        for (let r = 0; r < rules; r++) {
          const v = 255 - Math.round(255 * (d[r] || 0));
          for (let y = r * rowH; y < (r + 1) * rowH; y++) {
            const i = 4 * (y * STRIP_COLUMNS + x0 + c);
            img.data[i] = img.data[i + 1] = img.data[i + 2] = v;
            img.data[i + 3] = 255;
          }
        }
      });
      if (canvas.width !== STRIP_COLUMNS) canvas.width = STRIP_COLUMNS;
      if (canvas.height !== rules * rowH) canvas.height = rules * rowH;
      ctx.putImageData(img, 0, 0);
      station.degrees.drawn++;
      const last = columns[columns.length - 1];
      station.degrees.painted = last;  // the newest column on the canvas
      $('degrees_now').textContent = 'now: ' + last.map((v, i) => v > 0 ? `rule ${i + 1} ${v.toFixed(2)}` : '')
        .filter(Boolean).join(', ');
    },
  };
}

function labels(rules) {
  const el = $('degrees_labels');
  el.textContent = '';
  for (let r = 1; r <= rules; r++) {
    const s = document.createElement('span');
    s.textContent = r;
    el.appendChild(s);
  }
}

function showStatus(e) {
  const state = $('state');
  state.textContent = STATES[e.state] || 'state ' + e.state;
  state.className = e.state === 1 ? 'armed' : e.state === 2 ? 'failsafe' : '';
  const fault = $('fault');
  fault.textContent = FAULTS[e.fault] || 'fault ' + e.fault;
  fault.className = e.fault ? 'failsafe' : '';
  $('imu').textContent = IMU[e.imu] || e.imu;
  $('ctrl').textContent = controllerLabel(e.ctrl) + (e.law ? ' (status ' + e.law + ')' : '');
  $('flags').textContent = FLAGS.filter((_, i) => e.flags & (1 << i)).join(', ') || 'none';
  $('cycle').textContent = e.cycle_us + ' µs';
  $('ident_status').textContent = e.ident ? `${SIGNALS[e.ident_signal] || e.ident_signal} ` +
    `${IDENT[e.ident] || e.ident}` + (e.ident === 1 ? ` (${e.exc.toFixed(2)} %)` : '') : 'none yet';
  for (const k of ['frames', 'bad_crc', 'bad_length', 'unknown_type', 'skipped', 'lost',
                   'lost_degrees', 'rejected_cmds']) $(k).textContent = e[k];
}

// Asks the firmware for every parameter; the answers arrive as 'param' events. Needs no
// token (it changes nothing), only the station's own origin.
async function readParams() {
  const res = await fetch('/api/params/read', { method: 'POST' });
  if (!res.ok) say('parameter read refused (' + res.status + ')');
}

const paramRows = {};
function paramPanel(params) {
  const body = $('params').querySelector('tbody');
  for (const p of params) {
    const row = document.createElement('tr');
    row.innerHTML = `<td>${p.name}</td><td>${p.default}</td><td>${p.min} – ${p.max}` +
      `${p.disarmed_only ? ' (disarmed)' : ''}</td><td class="rig">–</td>` +
      `<td><input size="8" value="${p.default}"></td><td><button>Save to rig…</button></td>`;
    const input = row.querySelector('input');
    input.oninput = () => { input.dataset.edited = '1'; };
    row.querySelector('button').onclick = async () => {
      const body = `set ${p.name} ${input.value.trim()}`;
      if (!window.confirm(`Save "${body}" to the rig?`)) { say('not sent: ' + body); return; }
      const r = await send(body);
      if (r.ok) { delete input.dataset.edited; readParams(); }  // show what the rig took
    };
    paramRows[p.name] = row;
    body.appendChild(row);
  }
  $('params_read').onclick = readParams;
}

function showParam(e) {
  station.params[e.name] = e.value;
  const row = paramRows[e.name];
  if (!row) return;
  const text = String(+e.value.toPrecision(7));
  row.querySelector('.rig').textContent = text;
  const input = row.querySelector('input');
  if (!input.dataset.edited) input.value = text;
}

// --- replay --------------------------------------------------------------------------------
const TIME = ['t_s', 'time_s', 'host_time_s'];
const FIELDS = { ref: ['reference_deg', 'ref_deg'], est: ['theta_est_deg'], theta: ['theta_deg'],
                 u1: ['duty1_pct', 'u1_pct'], u2: ['duty2_pct', 'u2_pct'] };

// A trace.csv (simulated) or a recording (flown): named columns, time first or named.
function parseTrace(text, name) {
  const lines = text.split('\n');
  const head = lines[0].trim().split(',');
  const find = (names) => names.map((n) => head.indexOf(n)).find((i) => i >= 0);
  const ti = find(TIME);
  if (ti === undefined) throw new Error(name + ': no time column (t_s, time_s)');
  const idx = {};
  for (const [k, names] of Object.entries(FIELDS)) idx[k] = find(names);
  const cols = { t: [] };
  for (const k of Object.keys(idx)) if (idx[k] !== undefined) cols[k] = [];
  for (let r = 1; r < lines.length; r++) {
    if (!lines[r]) continue;
    const v = lines[r].split(',');
    cols.t.push(+v[ti]);
    for (const k of Object.keys(idx)) if (idx[k] !== undefined) cols[k].push(+v[idx[k]]);
  }
  return { name, cols };
}

const traces = [];
let replayCharts = [];
function drawReplay() {
  const t0 = performance.now();
  replayCharts.forEach((c) => c.destroy());
  replayCharts = [];
  if (!traces.length) { $('replay_info').textContent = ''; return; }
  const panels = [
    { el: $('replay_angle'), title: 'angle (replay)', unit: '°', keys: ['ref', 'theta', 'est'] },
    { el: $('replay_rotor'), title: 'rotor commands (replay)', unit: '%', keys: ['u1', 'u2'] },
  ];
  let points = 0;
  for (const panel of panels) {
    const tables = [], series = [];
    traces.forEach((tr, n) => {
      const keys = panel.keys.filter((k) => tr.cols[k]);
      if (!keys.length) return;
      tables.push([tr.cols.t].concat(keys.map((k) => tr.cols[k])));
      keys.forEach((k) => series.push(line(`${tr.name}: ${k}`, series.length,
                                           n ? { dash: [6, 3] } : {})));
      points += tr.cols.t.length * keys.length;
    });
    if (!tables.length) continue;
    const data = tables.length === 1 ? tables[0] : uPlot.join(tables);
    const c = chart(panel.el, panel.title, panel.unit, series, 260);
    c.setData(data);
    replayCharts.push(c);
  }
  station.replayCharts = replayCharts;
  station.replay.points = points;
  station.replay.traces = traces.length;
  return performance.now() - t0;
}

async function addTrace(load) {
  const t0 = performance.now();
  try {
    traces.push(parseTrace(...(await load())));
  } catch (e) {
    say(String(e.message || e));
    return;
  }
  drawReplay();
  // Stamped after the browser has laid out and painted the charts.
  await new Promise((done) => requestAnimationFrame(() => setTimeout(done, 0)));
  station.replay.ms = performance.now() - t0;
  const tr = traces[traces.length - 1];
  $('replay_info').textContent = `${tr.name}: ${tr.cols.t.length} rows, ` +
    `${(tr.cols.t[tr.cols.t.length - 1] - tr.cols.t[0]).toFixed(1)} s, ` +
    `drawn in ${station.replay.ms.toFixed(0)} ms`;
}

function startReplay(info) {
  for (const run of info.runs) {
    const b = document.createElement('button');
    b.textContent = run.name;
    b.className = 'run';
    b.onclick = () => addTrace(async () => {
      const res = await fetch('/api/runs/' + run.id);
      if (!res.ok) throw new Error(run.name + ': ' + res.status);
      return [await res.text(), run.name];
    });
    $('runs').appendChild(b);
  }
  $('file').onchange = () => {
    for (const f of $('file').files) addTrace(async () => [await f.text(), f.name]);
  };
  $('clear').onclick = () => { traces.length = 0; drawReplay(); };
}

fetch('/api/info').then((r) => r.json()).then((info) => {
  station.info = info;
  if (info.live) startLive(info);
  startReplay(info);
});
