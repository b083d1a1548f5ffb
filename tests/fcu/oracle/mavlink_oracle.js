// Second, independent MAVLink 2 implementation for the FCU tests: node-mavlink (npm) parses
// and serialises frames, and this script only moves bytes and field values in and out.
//   node mavlink_oracle.js decode FILE   FILE: one frame per line, hex; prints one JSON line per
//                                        frame node-mavlink accepts, then a summary line
//   node mavlink_oracle.js encode FILE   FILE: one JSON message per line
//                                        {msgid, seq, sysid, compid, fields:{name: value}};
//                                        prints each serialised frame as hex
'use strict';
const fs = require('fs');
const mav = require('node-mavlink');

const REGISTRY = {...mav.minimal.REGISTRY, ...mav.common.REGISTRY};

function toPlain(value) {
  if (typeof value === 'bigint') return Number(value);
  if (Array.isArray(value)) return value.map(toPlain);
  return value;
}

function decode(file) {
  const lines = fs.readFileSync(file, 'utf8').split('\n').filter((l) => l.trim().length);
  const bytes = Buffer.concat(lines.map((l) => Buffer.from(l.trim(), 'hex')));
  const splitter = new mav.MavLinkPacketSplitter();
  const parser = splitter.pipe(new mav.MavLinkPacketParser());
  const out = [];
  parser.on('data', (packet) => {
    const clazz = REGISTRY[packet.header.msgid];
    const record = {
      msgid: packet.header.msgid,
      seq: packet.header.seq,
      sysid: packet.header.sysid,
      compid: packet.header.compid,
      len: packet.header.payloadLength,
      crc: packet.crc,
      fields: null,
    };
    if (clazz) {
      const data = packet.protocol.data(packet.payload, clazz);
      record.name = clazz.MSG_NAME;
      record.fields = {};
      for (const f of clazz.FIELDS) record.fields[f.source] = toPlain(data[f.name]);
    }
    out.push(record);
  });
  parser.on('end', () => {
    for (const r of out) console.log(JSON.stringify(r));
    console.log(JSON.stringify({
      summary: true,
      valid: splitter.validPackages,
      invalid: splitter.invalidPackages,
      unknown: splitter.unknownPackagesCount,
    }));
  });
  splitter.end(bytes);
}

function encode(file) {
  const lines = fs.readFileSync(file, 'utf8').split('\n').filter((l) => l.trim().length);
  for (const line of lines) {
    const m = JSON.parse(line);
    const clazz = REGISTRY[m.msgid];
    if (!clazz) throw new Error('unknown msgid ' + m.msgid);
    const msg = new clazz();
    for (const f of clazz.FIELDS) {
      if (m.fields[f.source] !== undefined) msg[f.name] = m.fields[f.source];
    }
    const protocol = new mav.MavLinkProtocolV2(m.sysid, m.compid);
    console.log(protocol.serialize(msg, m.seq).toString('hex'));
  }
}

const [mode, file] = process.argv.slice(2);
if (mode === 'decode') decode(file);
else if (mode === 'encode') encode(file);
else {
  console.error('usage: mavlink_oracle.js decode|encode FILE');
  process.exit(2);
}
