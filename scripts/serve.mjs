// A tiny static file server for www/ (node:http, no dependency).
//
// As a module:   import { startServer } from './scripts/serve.mjs';
//                const { url, close } = await startServer({ root: 'www', port: 0 });
// As a command:  node scripts/serve.mjs [--root DIR] [--host HOST] [--port N]
//                (defaults: www/ next to this script's parent, 127.0.0.1, $PORT or 8000)
//
// Serves GET and HEAD only; a directory serves its index.html; paths that
// would leave the root (../, encoded or not, or symlinks pointing outside)
// get 404. Files are sent with the correct MIME type (application/wasm for
// .wasm, text/javascript for .js and .mjs) and `Cache-Control: no-cache`, so
// a rebuilt package is picked up on reload.

import { createServer } from 'node:http';
import { createReadStream } from 'node:fs';
import { realpath, stat } from 'node:fs/promises';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.jpeg': 'image/jpeg',
  '.gif': 'image/gif',
  '.ico': 'image/x-icon',
  '.webp': 'image/webp',
  '.txt': 'text/plain; charset=utf-8',
  '.md': 'text/markdown; charset=utf-8',
  '.csv': 'text/csv; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.woff2': 'font/woff2',
};

/** The MIME type for a file name (by extension). */
export function mimeType(file) {
  return MIME[path.extname(file).toLowerCase()] ?? 'application/octet-stream';
}

function isInside(root, candidate) {
  const rel = path.relative(root, candidate);
  return rel === '' || (!rel.startsWith('..') && !path.isAbsolute(rel));
}

/**
 * Resolves a request path to a file under root, or null when it does not
 * exist or would escape root.
 */
async function resolveFile(root, urlPath) {
  let decoded;
  try {
    decoded = decodeURIComponent(urlPath);
  } catch {
    return null;
  }
  if (decoded.includes('\0')) return null;
  const candidate = path.resolve(root, '.' + path.posix.normalize('/' + decoded));
  if (!isInside(root, candidate)) return null;
  let real;
  try {
    real = await realpath(candidate);
  } catch {
    return null;
  }
  if (!isInside(root, real)) return null;
  let info = await stat(real);
  if (info.isDirectory()) {
    real = path.join(real, 'index.html');
    try {
      info = await stat(real);
    } catch {
      return null;
    }
  }
  return info.isFile() ? { file: real, size: info.size } : null;
}

/**
 * Starts serving `root`. Resolves once listening, with the base URL (ending
 * in '/') and a `close()` that stops the server and resolves when it has.
 * `port: 0` picks a free port.
 */
export async function startServer({ root, host = '127.0.0.1', port = 8000 } = {}) {
  if (!root) throw new Error('startServer: root is required');
  const realRoot = await realpath(path.resolve(root));
  const server = createServer(async (req, res) => {
    if (req.method !== 'GET' && req.method !== 'HEAD') {
      res.writeHead(405, { Allow: 'GET, HEAD' }).end();
      return;
    }
    const urlPath = (req.url ?? '/').split('?')[0].split('#')[0];
    let found = null;
    try {
      found = await resolveFile(realRoot, urlPath);
    } catch {
      found = null;
    }
    if (!found) {
      res.writeHead(404, { 'Content-Type': 'text/plain; charset=utf-8' }).end('not found\n');
      return;
    }
    res.writeHead(200, {
      'Content-Type': mimeType(found.file),
      'Content-Length': found.size,
      'Cache-Control': 'no-cache',
      'X-Content-Type-Options': 'nosniff',
    });
    if (req.method === 'HEAD') {
      res.end();
      return;
    }
    const stream = createReadStream(found.file);
    stream.on('error', () => res.destroy());
    stream.pipe(res);
  });
  await new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, host, () => {
      server.off('error', reject);
      resolve();
    });
  });
  const address = server.address();
  const shownHost = address.family === 'IPv6' ? `[${address.address}]` : address.address;
  const url = `http://${shownHost}:${address.port}/`;
  const close = () =>
    new Promise((resolve) => {
      server.close(() => resolve());
      server.closeAllConnections?.();
    });
  return { url, close };
}

function parseArgs(argv) {
  const here = path.dirname(fileURLToPath(import.meta.url));
  const options = {
    root: path.join(here, '..', 'www'),
    host: '127.0.0.1',
    port: Number(process.env.PORT ?? 8000),
  };
  for (let i = 0; i < argv.length; i += 1) {
    const flag = argv[i];
    const value = argv[i + 1];
    if (flag === '--root' && value !== undefined) options.root = value;
    else if (flag === '--host' && value !== undefined) options.host = value;
    else if (flag === '--port' && value !== undefined) options.port = Number(value);
    else {
      throw new Error(`unknown argument ${flag} (usage: serve.mjs [--root DIR] [--host HOST] [--port N])`);
    }
    i += 1;
  }
  if (!Number.isInteger(options.port) || options.port < 0 || options.port > 65535) {
    throw new Error(`port: must be an integer in 0..65535 (got ${options.port})`);
  }
  return options;
}

const isMain = process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url);
if (isMain) {
  try {
    const { url, close } = await startServer(parseArgs(process.argv.slice(2)));
    console.log(`Serving the munav demo at ${url}  (Ctrl-C to stop)`);
    const stop = () => close().then(() => process.exit(0));
    process.on('SIGINT', stop);
    process.on('SIGTERM', stop);
  } catch (error) {
    console.error(`serve: ${error.message}`);
    process.exit(2);
  }
}
