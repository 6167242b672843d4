// A tiny static server on 127.0.0.1 for the package tests: serves one folder (the consumer project,
// node_modules/ included) as a plain web host would, and logs every request with its status.

import { createReadStream } from "node:fs";
import { stat } from "node:fs/promises";
import { createServer } from "node:http";
import { extname, join, normalize, sep } from "node:path";

const TYPES: Record<string, string> = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".json": "application/json",
  ".md": "text/markdown; charset=utf-8",
};

export interface StaticServer {
  url: string;
  /** Every request so far: its path and the status sent. */
  readonly log: { path: string; status: number }[];
  close(): Promise<void>;
}

export function serveFolder(dir: string): Promise<StaticServer> {
  const log: { path: string; status: number }[] = [];
  const server = createServer(async (request, response) => {
    const path = decodeURIComponent(new URL(request.url ?? "/", "http://localhost").pathname);
    const file = normalize(join(dir, path));
    const reply = (status: number, type = "text/plain") => {
      log.push({ path, status });
      response.writeHead(status, { "content-type": type, "cache-control": "no-store" });
    };
    if (file !== dir && !file.startsWith(dir + sep)) return (reply(403), response.end());
    try {
      if (!(await stat(file)).isFile()) throw new Error("not a file");
    } catch {
      return (reply(404), response.end("not found"));
    }
    reply(200, TYPES[extname(file)] ?? "application/octet-stream");
    createReadStream(file).pipe(response);
  });
  return new Promise((done, fail) => {
    server.once("error", fail);
    server.listen(0, "127.0.0.1", () => {
      const address = server.address();
      const port = typeof address === "object" && address !== null ? address.port : 0;
      done({
        url: `http://127.0.0.1:${port}/`,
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
