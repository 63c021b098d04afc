// Strokes the U = UL line off the page's thread (render.js `Renderer.useContourWorker`;
// the demo page starts it, app.js): a maze's line is ~10 k dashed segments,
// tens of ms to rasterise in software rendering, a few times a second while a
// run plays. Same calls as on the page (geometry.js `strokeContour`), on an
// OffscreenCanvas of the contour layer's size; the result goes back as an
// ImageBitmap (transferred), which the page blends as it blends its own layer.
// A large map's line is traced here as well (geometry.js `fieldContour`,
// `contourToCanvas`: the page's own functions), from the field it sent.
//
// In:  {id, width, height (device px), dpr, xy: Float64Array (the segments' endpoints, canvas CSS px)},
//      or in place of xy {trace: {ul, fieldId, view: {cx, cy, scale}, cssWidth, cssHeight},
//      field: {values, cols, rows, box, rho_max} | null (null: the one sent last, numbered fieldId)}
// Out: {id, bitmap} ({id, bitmap, count: the traced line's segments} for a trace), or {id, error} when it could not draw.

import { strokeContour, fieldContour, contourToCanvas } from './geometry.js';

let canvas = null;
let field = null;
let fieldId = 0;

self.onmessage = (e) => {
  const { id, width, height, dpr, trace } = e.data;
  try {
    let { xy } = e.data;
    let count;
    if (trace) {
      if (e.data.field) {
        field = e.data.field;
        fieldId = trace.fieldId;
      }
      if (!field || fieldId !== trace.fieldId) throw new Error(`no field ${trace.fieldId} to trace`);
      const segments = fieldContour(field, trace.ul);
      count = segments.length / 4;
      xy = contourToCanvas(segments, trace.view, trace.cssWidth, trace.cssHeight);
    }
    if (!canvas || canvas.width !== width || canvas.height !== height) canvas = new OffscreenCanvas(width, height);
    strokeContour(canvas.getContext('2d'), xy, dpr);
    const bitmap = canvas.transferToImageBitmap();
    self.postMessage(count === undefined ? { id, bitmap } : { id, bitmap, count }, [bitmap]);
  } catch (err) {
    self.postMessage({ id, error: String(err?.message ?? err) });
  }
};
