// node tools/npm/validate.js FILE.glb: the Khronos glTF validator's report on FILE (errors,
// warnings, infos and the first messages); exit 1 when it finds an error.
const fs = require("fs");
const validator = require("gltf-validator");
const path = process.argv[2];
const data = new Uint8Array(fs.readFileSync(path));
validator
  .validateBytes(data, { maxIssues: 50 })
  .then((report) => {
    const i = report.issues;
    console.log(`${path}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos`);
    for (const m of i.messages.slice(0, 20)) {
      console.log(`  ${["error", "warning", "info", "hint"][m.severity]} ${m.code}: ${m.message} (${m.pointer || ""})`);
    }
    process.exit(i.numErrors > 0 ? 1 : 0);
  })
  .catch((e) => {
    console.error(`${path}: the validator failed: ${e}`);
    process.exit(1);
  });
