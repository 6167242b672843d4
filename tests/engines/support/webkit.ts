// WebKit: Debian's webkit2gtk-driver. WebKitWebDriver drives WebKitGTK's MiniBrowser over classic
// WebDriver (plain HTTP + JSON, spoken here with fetch); MiniBrowser needs a display, so the
// driver runs under `xvfb-run -a`, which starts a private Xvfb and stops it when the driver exits.

import { spawn, type ChildProcess } from "node:child_process";
import { once } from "node:events";
import { createServer } from "node:net";
import { requireExecutable, type Engine } from "./engine.ts";

export const WEBKIT_DRIVER = process.env.WEBKIT_DRIVER ?? "/usr/bin/WebKitWebDriver";
export const MINIBROWSER = process.env.MINIBROWSER_PATH ?? "/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser";

function freePort(): Promise<number> {
  return new Promise((done, fail) => {
    const server = createServer();
    server.once("error", fail);
    server.listen(0, "127.0.0.1", () => {
      const address = server.address();
      const port = typeof address === "object" && address ? address.port : 0;
      server.close(() => done(port));
    });
  });
}

const sleep = (ms: number) => new Promise((done) => setTimeout(done, ms));

interface Reply {
  value: unknown;
}

async function request(base: string, method: string, path: string, body?: unknown): Promise<unknown> {
  const response = await fetch(base + path, {
    method,
    headers: { "content-type": "application/json; charset=utf-8" },
    body: body === undefined ? undefined : JSON.stringify(body),
  });
  const reply = (await response.json()) as Reply;
  if (!response.ok) {
    const value = reply.value as { error?: string; message?: string } | null;
    throw new Error(`WebDriver ${method} ${path}: ${response.status} ${value?.error ?? ""} ${value?.message ?? ""}`);
  }
  return reply.value;
}

/** Ends the driver, MiniBrowser and Xvfb: the whole process group xvfb-run leads. */
function stop(child: ChildProcess): void {
  if (child.pid === undefined || child.exitCode !== null || child.signalCode !== null) return;
  try {
    process.kill(-child.pid, "SIGTERM");
  } catch {
    // already gone
  }
}

export async function launchWebKitEngine(): Promise<Engine> {
  requireExecutable("/usr/bin/xvfb-run", "xvfb");
  requireExecutable(WEBKIT_DRIVER, "webkit2gtk-driver");
  requireExecutable(MINIBROWSER, "webkit2gtk-driver");
  const port = await freePort();
  const base = `http://127.0.0.1:${port}`;
  // detached: its own process group, so that stop() reaches Xvfb and MiniBrowser as well.
  const child = spawn("xvfb-run", ["-a", WEBKIT_DRIVER, `--port=${port}`], {
    detached: true,
    stdio: ["ignore", "ignore", "pipe"],
  });
  let stderr = "";
  child.stderr!.on("data", (chunk: Buffer) => (stderr = (stderr + chunk.toString()).slice(-2000)));
  const exited = once(child, "exit");
  let sessionId: string | null = null;
  try {
    const started = Date.now();
    for (;;) {
      if (child.exitCode !== null) throw new Error(`WebKitWebDriver exited: ${stderr}`);
      try {
        const status = (await request(base, "GET", "/status")) as { ready?: boolean };
        if (status.ready) break;
      } catch {
        // not listening yet
      }
      if (Date.now() - started > 30_000) throw new Error(`WebKitWebDriver did not start: ${stderr}`);
      await sleep(100);
    }
    const session = (await request(base, "POST", "/session", {
      capabilities: {
        alwaysMatch: {
          browserName: "MiniBrowser",
          "webkitgtk:browserOptions": { binary: MINIBROWSER, args: ["--automation"] },
        },
      },
    })) as { sessionId: string; capabilities: { browserVersion?: string } };
    sessionId = session.sessionId;
    const at = `/session/${sessionId}`;
    await request(base, "POST", `${at}/timeouts`, { script: 90_000, pageLoad: 60_000 });
    await request(base, "POST", `${at}/window/rect`, { width: 1280, height: 800 }).catch(() => undefined);
    return {
      name: "webkit",
      version: `WebKitGTK ${session.capabilities.browserVersion ?? "?"}`,
      async open(url) {
        await request(base, "POST", `${at}/url`, { url });
      },
      async evaluate<T>(expression: string): Promise<T> {
        // Classic WebDriver has no awaited result: an async script calls its last argument.
        const script = `const done = arguments[arguments.length - 1];
Promise.resolve().then(() => (${expression})).then(
  (value) => done({ ok: true, value }),
  (error) => done({ ok: false, error: String((error && error.stack) || error) }),
);`;
        const result = (await request(base, "POST", `${at}/execute/async`, { script, args: [] })) as
          { ok: true; value: T } | { ok: false; error: string };
        if (!result.ok) throw new Error(result.error);
        return result.value;
      },
      async close() {
        await request(base, "DELETE", at).catch(() => undefined);
        stop(child);
        await Promise.race([exited, sleep(5_000)]);
      },
    };
  } catch (error) {
    if (sessionId !== null) await request(base, "DELETE", `/session/${sessionId}`).catch(() => undefined);
    stop(child);
    throw error;
  }
}
