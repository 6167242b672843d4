// dist/ served under a sub-path (e.g. /some/sub/path/), as a real host might: every request is
// logged with its status, and chosen pages get extra headers such as a Content-Security-Policy.

import { createReadStream } from "node:fs";
import { stat } from "node:fs/promises";
import { createServer, type OutgoingHttpHeaders } from "node:http";
import { extname, join, normalize, sep } from "node:path";
import { DIST, type Served } from "./server.ts";

const TYPES: Record<string, string> = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".json": "application/json",
};

/** A strict policy for embedding pages: only the site's own files, no inline code or styles. */
export const STRICT_CSP = "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data: blob:";

export interface SubpathServer extends Served {
  /** Every request so far: path and status. */
  readonly log: { path: string; status: number }[];
}

export interface SubpathOptions {
  /** Where dist/ appears, with leading and trailing slashes. */
  prefix: string;
  dir?: string;
  /** Extra headers for a file (path relative to dist/, e.g. "embed.html"). */
  headers?: (file: string) => OutgoingHttpHeaders;
}

export function serveUnder({ prefix, dir = DIST, headers = () => ({}) }: SubpathOptions): Promise<SubpathServer> {
  const log: { path: string; status: number }[] = [];
  const server = createServer(async (request, response) => {
    const path = decodeURIComponent(new URL(request.url ?? "/", "http://localhost").pathname);
    const reply = (status: number, head: OutgoingHttpHeaders = {}) => {
      log.push({ path, status });
      response.writeHead(status, head);
    };
    if (!path.startsWith(prefix)) return reply(404), response.end("outside the site");
    let relative = path.slice(prefix.length);
    let file = normalize(join(dir, relative));
    if (file !== dir && !file.startsWith(dir + sep)) return reply(403), response.end();
    try {
      if ((await stat(file)).isDirectory()) {
        file = join(file, "index.html");
        relative = join(relative, "index.html");
      }
      await stat(file);
    } catch {
      return reply(404), response.end("not found");
    }
    reply(200, { "content-type": TYPES[extname(file)] ?? "application/octet-stream", "cache-control": "no-cache", ...headers(relative) });
    createReadStream(file).pipe(response);
  });
  return new Promise((done, fail) => {
    server.once("error", fail);
    server.listen(0, "127.0.0.1", () => {
      const address = server.address();
      const port = typeof address === "object" && address ? address.port : 0;
      done({
        url: `http://127.0.0.1:${port}${prefix}`,
        log,
        close: () => new Promise((closed) => {
          server.closeAllConnections();
          server.close(() => closed());
        }),
      });
    });
  });
}
