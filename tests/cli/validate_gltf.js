#!/usr/bin/env node
// Runs the Khronos glTF-Validator (npm package gltf-validator) on one .glb/.gltf file and prints
// its counts and every message. Exit 0 only with 0 errors and 0 warnings.
//   NODE_PATH=build/dev/tests/gltf_validator/node_modules node validate_gltf.js FILE
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');

const file = process.argv[2];
if (!file) {
  console.error('usage: validate_gltf.js FILE.glb|FILE.gltf');
  process.exit(2);
}
const bytes = new Uint8Array(fs.readFileSync(file));
validator
  .validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        fs.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri)), (err, data) =>
          err ? reject(err.toString()) : resolve(new Uint8Array(data)));
      }),
  })
  .then((report) => {
    const i = report.issues;
    console.log(`${path.basename(file)}: glTF-Validator ${report.validatorVersion}: ` +
                `${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ` +
                `${i.numHints} hints`);
    for (const m of i.messages) {
      const level = ['error', 'warning', 'info', 'hint'][m.severity];
      console.log(`  ${level} ${m.code} ${m.pointer || ''} ${m.message}`);
    }
    process.exit(i.numErrors === 0 && i.numWarnings === 0 ? 0 : 1);
  })
  .catch((error) => {
    console.error(`${file}: the validator failed: ${error}`);
    process.exit(1);
  });
