// Validates .glb files with the Khronos glTF validator (npm package gltf-validator):
//   NODE_PATH=<folder with node_modules> node gltf_validate.js FILE.glb ...
const fs = require('fs');
const v = require('gltf-validator');
(async () => {
  let bad = 0;
  for (const f of process.argv.slice(2)) {
    const r = await v.validateBytes(new Uint8Array(fs.readFileSync(f)));
    const i = r.issues;
    console.log(`${f}: ${i.numErrors} errors, ${i.numWarnings} warnings`);
    for (const m of i.messages.filter(m => m.severity <= 1).slice(0, 5)) console.log('  ', m.severity, m.code, m.message, m.pointer || '');
    if (i.numErrors > 0) bad++;
  }
  process.exit(bad ? 1 : 0);
})();
