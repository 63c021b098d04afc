// Makes a large grid obstacle's bitmap off the page's thread (gridimage.js):
// decoding the cells of a 2048 × 2048 map and writing a pixel per occupied
// cell take a tenth of a second or more. The bitmap goes back transferred.
//
// In:  {id, width, height, cells (the grid's base64 bitset), fill (grid.js `pixelWord`)}
// Out: {id, bitmap}, or {id, error} when the grid is malformed or could not be drawn.

import { decodeCells, fillGridPixels } from './grid.js';

self.onmessage = async (e) => {
  const { id, width, height, cells, fill } = e.data;
  try {
    const bits = decodeCells(cells, width, height);
    if (!bits) throw new Error('cells: not the base64 of the grid');
    const img = new ImageData(width, height);
    fillGridPixels(img, bits, width, height, fill);
    const bitmap = await createImageBitmap(img);
    self.postMessage({ id, bitmap }, [bitmap]);
  } catch (err) {
    self.postMessage({ id, error: String(err?.message ?? err) });
  }
};
