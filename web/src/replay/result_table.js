// The gait's numbers (the `result` object of the recording, i.e. `snakebot eval --json`) as a table; the
// headline fields first, in the order a reader asks about them, then whatever else the result carries.
// [key, label, decimals, hint]
const HEADLINE = [
  ['fitness', 'fitness', 2, '100 = a displacement of 2 body lengths over the trial; the task\'s measured part ' +
   '(by default the second half) and the lower of the confirming trials (config: fitness.*)'],
  ['velocity', 'velocity', 3, 'units/s of the centre of mass over the whole trial (the seed\'s measure)'],
  ['distance', 'distance', 3, 'units, horizontal'],
  ['heading_deg', 'heading', 1, 'degrees to the initial long axis: 90 = sidewinding, 0 = forward'],
  ['valid', 'valid', null, ''],
  ['flags', 'flags', null, 'why a trial is invalid: launch, nonfinite, explosion'],
];
const OTHER_DECIMALS = 3;  // for non-integer numbers outside the headline

function cell(tr, tag, text, className) {
  const el = document.createElement(tag);
  el.textContent = text;
  if (className) el.className = className;
  tr.appendChild(el);
  return el;
}

// JSON cannot tell 42.0 from 42, so the headline numbers get fixed decimals (`decimals`); other numbers
// (decimals null) stay integers when they are.
function formatValue(value, decimals) {
  if (typeof value === 'number') {
    if (decimals !== null) return value.toFixed(decimals);
    return Number.isInteger(value) ? String(value) : value.toFixed(OTHER_DECIMALS);
  }
  if (Array.isArray(value)) return value.map((v) => formatValue(v, decimals)).join(', ');
  return String(value);
}

function addRow(table, label, value, decimals, hint) {
  const tr = document.createElement('tr');
  cell(tr, 'th', label);
  const td = cell(tr, 'td', '', 'num');
  if (label === 'valid') {
    const badge = cell(td, 'span', value ? 'valid' : 'invalid', `badge ${value ? 'ok' : 'bad'}`);
    badge.id = 'valid-badge';
  } else if (Array.isArray(value) && value.length === 0) {
    td.textContent = 'none';
  } else {
    td.textContent = formatValue(value, decimals);
  }
  cell(tr, 'td', hint || '', 'hint');
  table.appendChild(tr);
}

export function showResult(recording) {
  const result = recording.result;
  const name = recording.genome || 'genome';
  document.title = `Snakebot replay: ${name}`;
  document.getElementById('title').textContent = `Snakebot replay: ${name}`;
  const steps = recording.frames.length - 1;
  document.getElementById('subtitle').textContent =
      `${recording.body.segments} segments of radius ${recording.body.radius}, ` +
      `${steps} control steps at ${recording.control_hz} Hz` +
      (typeof result.fitness === 'number' ? ` · fitness ${result.fitness.toFixed(2)}` : '') +
      (typeof result.heading_deg === 'number' ? ` · heading ${result.heading_deg.toFixed(1)}°` : '');

  const table = document.getElementById('result');
  const shown = new Set();
  for (const [key, label, decimals, hint] of HEADLINE) {
    if (!(key in result)) continue;
    addRow(table, label, result[key], decimals, hint);
    shown.add(key);
  }
  for (const [key, value] of Object.entries(result)) {
    if (shown.has(key)) continue;
    // A nested object (the task's own figures, `extra`) shows one row per entry, under its own name.
    if (value !== null && typeof value === 'object' && !Array.isArray(value)) {
      for (const [name, v] of Object.entries(value)) addRow(table, name, v, null, "the task's own figure");
    } else {
      addRow(table, key, value, null, '');
    }
  }
}
