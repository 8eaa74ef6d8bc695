// Decodes a candump -L log with the npm package candied and twip.dbc, for
// tests/hil/candied_hil_test.cpp to compare with the project's decoders.
// Usage: node candied_decode.cjs DBC LOG   (NODE_PATH must reach node_modules/candied)
// Prints "errors N" (the DBC's parse errors, each on stderr), then one line per log line:
//   LINE ID MESSAGE Signal=value ...   (a data frame the DBC knows)
//   LINE ID ?                          (an id the DBC does not know)
//   LINE ID remote                     (a remote request: nothing to decode)
// candied returns a float signal (SIG_VALTYPE_ 1) as its integer bit pattern: reinterpreted
// here as IEEE 754 binary32. Values print in JavaScript's shortest round-trip form.
'use strict';
const fs = require('fs');
const { Dbc, Can } = require('candied');

const [dbcPath, logPath] = process.argv.slice(2);
const dbc = new Dbc();
const data = dbc.load(fs.readFileSync(dbcPath, 'utf8'));
let errorCount = 0;
for (const [line, errors] of dbc.errors) {
  for (const e of errors) {
    errorCount += 1;
    console.error(`${dbcPath}:${line}: ${e.message || e}`);
  }
}
console.log(`errors ${errorCount}`);

const floatSignals = new Set();
for (const message of data.messages.values()) {
  for (const signal of message.signals.values()) {
    if (signal.dataType === 'float') floatSignals.add(`${message.id}/${signal.name}`);
  }
}
const asFloat32 = (raw) => {
  const view = new DataView(new ArrayBuffer(4));
  view.setUint32(0, raw >>> 0, true);
  return view.getFloat32(0, true);
};

const can = new Can();
can.database = data;
const lineRe = /^\(\d+\.\d+\) \S+ ([0-9A-F]{3}|[0-9A-F]{8})#(R\d?|[0-9A-F]*)$/;
const out = [];
fs.readFileSync(logPath, 'utf8').split('\n').forEach((text, index) => {
  if (text === '') return;
  const m = lineRe.exec(text);
  if (!m) {
    out.push(`${index + 1} - unparsed`);
    return;
  }
  const id = parseInt(m[1], 16);
  const extended = m[1].length === 8;
  if (m[2].startsWith('R')) {
    out.push(`${index + 1} ${id} remote`);
    return;
  }
  const payload = [];
  for (let i = 0; i < m[2].length; i += 2) payload.push(parseInt(m[2].slice(i, i + 2), 16));
  const bound = can.decode(can.createFrame(id, payload, extended));
  if (bound === undefined) {
    out.push(`${index + 1} ${id} ?`);
    return;
  }
  const fields = [];
  for (const [name, signal] of bound.boundSignals) {
    const value = floatSignals.has(`${id}/${name}`) ? asFloat32(signal.rawValue) : signal.value;
    fields.push(`${name}=${value}`);
  }
  out.push(`${index + 1} ${id} ${bound.name} ${fields.join(' ')}`.trimEnd());
});
process.stdout.write(out.join('\n') + '\n');
