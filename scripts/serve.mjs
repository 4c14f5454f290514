// `make serve`: serves a folder (default build/web) on http://127.0.0.1:PORT (default 8080;
// PORT=0 picks a free one). Static files only, with the MIME types module workers and
// WebAssembly need. Imported by the browser tests as well.

import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const types = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8', '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8', '.json': 'application/json', '.wasm': 'application/wasm', '.svg': 'image/svg+xml',
  '.map': 'text/plain; charset=utf-8', '.scen': 'text/plain; charset=utf-8', '.txt': 'text/plain; charset=utf-8',
  '.png': 'image/png',
};

/** Starts serving `folder` on 127.0.0.1:`port`; resolves to the http.Server once listening. */
export function serve(folder, port) {
  const base = path.resolve(folder);
  const server = http.createServer((request, response) => {
    const url = new URL(request.url, 'http://127.0.0.1');
    let file = path.join(base, decodeURIComponent(url.pathname));
    const inside = path.relative(base, file);
    if (inside.startsWith('..') || path.isAbsolute(inside)) {
      response.writeHead(403).end();
      return;
    }
    if (fs.existsSync(file) && fs.statSync(file).isDirectory()) file = path.join(file, 'index.html');
    fs.readFile(file, (error, data) => {
      if (error) {
        response.writeHead(404, { 'Content-Type': 'text/plain' }).end('not found');
        return;
      }
      response.writeHead(200, {
        'Content-Type': types[path.extname(file)] ?? 'application/octet-stream',
        'Cache-Control': 'no-store',
      });
      response.end(data);
    });
  });
  return new Promise((resolve) => server.listen(port, '127.0.0.1', () => resolve(server)));
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const folder = process.argv[2] ?? 'build/web';
  const server = await serve(folder, Number(process.env.PORT ?? 8080));
  console.log(`serving ${folder} on http://127.0.0.1:${server.address().port}/ (Ctrl-C stops)`);
}
