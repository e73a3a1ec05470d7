// Bundles src/main.js and the parts of three.js it uses into
// dist/smact-view.js, which crates/view embeds with include_str!.
// Run after changing src/: `npm ci && node build.mjs` (in crates/view/js).
// The bundle is committed, so an ordinary cargo build needs no npm.
import { build } from "esbuild";

await build({
  entryPoints: ["src/main.js"],
  bundle: true,
  format: "iife",
  minify: true,
  target: ["es2020"],
  legalComments: "eof", // keep three.js's MIT licence notice
  outfile: "dist/smact-view.js",
  logLevel: "info",
});
