// The maps worker: `importMap` and `parseScen` run here, in the worker's own
// copy of the maps module (pkg/munav_maps_bg.wasm), so that decoding a large
// map (16 M cells of a 4000 × 4000 picture: seconds) leaves the page's
// thread free to draw and take input (maps.js). Messages in:
// {id, op: 'importMap' | 'parseScen', args}; out: {id, ok: true, value} or
// {id, ok: false, message} (the module's refusal, word for word).

import { mapsFunctions } from './pkg/maps-loader.js';

const maps = mapsFunctions((glue) => glue.default());

self.onmessage = async (e) => {
  const { id, op, args } = e.data;
  try {
    if (op !== 'importMap' && op !== 'parseScen') throw new Error(`unknown operation ${op}`);
    const value = await maps[op](...args);
    self.postMessage({ id, ok: true, value });
  } catch (err) {
    self.postMessage({ id, ok: false, message: err instanceof Error ? err.message : String(err) });
  }
};
