// Builds the viewer's template: template.html with viewer.css, the pinned npm
// libraries (package-lock.json; installed by `npm ci` at build time) and
// viewer.js inlined. `sdg view` fills in the data. Usage: node build.js NODE_MODULES OUT
'use strict';
const fs = require('fs');
const path = require('path');
const [modules, out] = process.argv.slice(2);
const here = __dirname;
const read = (p) => fs.readFileSync(p, 'utf8');
const libs = [path.join(modules, 'gl-matrix', 'gl-matrix-min.js')];
const html = read(path.join(here, 'template.html'))
  .replace('/*SDG_VIEWER_CSS*/', () => read(path.join(here, 'viewer.css')))
  .replace('/*SDG_VIEWER_LIBS*/', () => libs.map(read).join('\n').replace(/<\/script/gi, '<\\/script'))
  .replace('/*SDG_VIEWER_JS*/', () => read(path.join(here, 'viewer.js')));
fs.writeFileSync(out, html);
