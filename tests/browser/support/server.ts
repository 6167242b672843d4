// The production build served on 127.0.0.1: what the browser tests and the render benchmark
// load. A tiny static server is enough; it serves dist/ and nothing outside it.

import { createReadStream } from "node:fs";
import { stat } from "node:fs/promises";
import { createServer, type OutgoingHttpHeaders, type Server } from "node:http";
import { extname, join, normalize, resolve, sep } from "node:path";
import { createGzip } from "node:zlib";
import { build } from "vite";

export const ROOT = resolve(import.meta.dirname, "../../..");
/** dist/, or BROWSER_DIST: a folder of its own, so that two runs at once never race on one build. */
export const DIST = process.env.BROWSER_DIST ? resolve(process.env.BROWSER_DIST) : join(ROOT, "dist");

const TYPES: Record<string, string> = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".json": "application/json",
  ".ico": "image/x-icon",
  ".woff2": "font/woff2",
};

export async function buildApp(): Promise<void> {
  const build_ = { outDir: DIST, emptyOutDir: true };
  await build({ root: ROOT, configFile: join(ROOT, "vite.config.ts"), logLevel: "warn", build: build_ });
}

/** The <quintic-loop> module into dist/widget/, after buildApp (which empties dist/). */
export async function buildWidget(): Promise<void> {
  const build_ = { outDir: join(DIST, "widget") };
  await build({ root: ROOT, configFile: join(ROOT, "vite.widget.config.ts"), logLevel: "warn", build: build_ });
}

export interface Served {
  url: string;
  close(): Promise<void>;
}

export interface LoggedServer extends Served {
  /** Every request so far: path and status. */
  readonly log: { path: string; status: number }[];
}

export interface ServeOptions {
  /** Where dist/ appears, with leading and trailing slashes: "/" or e.g. "/some/sub/path/". */
  prefix?: string;
  dir?: string;
  /** Extra headers for a file (path relative to dist/, e.g. "embed.html"). */
  headers?: (file: string) => OutgoingHttpHeaders;
  /** gzip text files for clients that accept it, as static hosts do (the Lighthouse audit). */
  compress?: boolean;
}

/** dist/ (or `dir`) served under `prefix`; anything outside it is a 404, logged like the rest. */
export function serveUnder({
  prefix = "/",
  dir = DIST,
  headers = () => ({}),
  compress = false,
}: ServeOptions = {}): Promise<LoggedServer> {
  const log: { path: string; status: number }[] = [];
  const server: Server = createServer(async (request, response) => {
    const path = decodeURIComponent(new URL(request.url ?? "/", "http://localhost").pathname);
    const reply = (status: number, head: OutgoingHttpHeaders = {}) => {
      log.push({ path, status });
      response.writeHead(status, head);
    };
    if (!path.startsWith(prefix)) return (reply(404), response.end("outside the site"));
    let relative = path.slice(prefix.length);
    let file = normalize(join(dir, relative));
    if (file !== dir && !file.startsWith(dir + sep)) return (reply(403), response.end());
    try {
      if ((await stat(file)).isDirectory()) {
        file = join(file, "index.html");
        relative = join(relative, "index.html");
      }
      await stat(file);
    } catch {
      return (reply(404, { "content-type": "text/plain" }), response.end("not found"));
    }
    const type = TYPES[extname(file)] ?? "application/octet-stream";
    const gzip =
      compress &&
      /^(text\/|application\/json|image\/svg)/.test(type) &&
      /\bgzip\b/.test(String(request.headers["accept-encoding"] ?? ""));
    reply(200, {
      "content-type": type,
      "cache-control": "no-cache",
      ...(gzip ? { "content-encoding": "gzip", vary: "accept-encoding" } : {}),
      ...headers(relative),
    });
    if (gzip) createReadStream(file).pipe(createGzip()).pipe(response);
    else createReadStream(file).pipe(response);
  });
  return new Promise((done, fail) => {
    server.once("error", fail);
    server.listen(0, "127.0.0.1", () => {
      const address = server.address();
      const port = typeof address === "object" && address ? address.port : 0;
      done({
        url: `http://127.0.0.1:${port}${prefix}`,
        log,
        close: () =>
          new Promise((closed) => {
            server.closeAllConnections();
            server.close(() => closed());
          }),
      });
    });
  });
}

/** dist/ at the root of a local site. */
export function serve(dir = DIST): Promise<Served> {
  return serveUnder({ dir });
}
