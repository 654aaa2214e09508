// Runs the Khronos glTF validator on one file and prints one JSON line:
// {"errors": N, "warnings": N, "vertices": N, "messages": [...]}. Exit 0 when it ran.
// usage: node validate_gltf.js FILE.glb
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');
const file = process.argv[2];
const bytes = new Uint8Array(fs.readFileSync(file));
validator.validateBytes(bytes, { uri: path.basename(file), maxIssues: 100 })
  .then((report) => {
    const messages = (report.issues.messages || []).filter((m) => m.severity === 0)
      .map((m) => `${m.code} ${m.pointer || ''} ${m.message}`);
    console.log(JSON.stringify({
      errors: report.issues.numErrors,
      warnings: report.issues.numWarnings,
      vertices: report.info ? report.info.totalVertexCount : 0,
      messages,
    }));
  })
  .catch((e) => { console.log(JSON.stringify({ errors: -1, messages: [String(e)] })); process.exit(2); });
