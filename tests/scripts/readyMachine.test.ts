// scripts/ready-machine.sh, npm test's pretest: silent when the browsers are there, and on a
// machine without them (hidden through the tests' own path variables) it stops at once, naming
// what is missing and the one command that installs it, unless it may install it itself.

import { spawnSync } from "node:child_process";
import { join } from "node:path";
import { describe, expect, it } from "vitest";

const SCRIPT = join(import.meta.dirname, "../../scripts/ready-machine.sh");
const PRESENT = process.execPath; // an executable that exists on every machine running this test

function ready(env: Record<string, string>) {
  const all = {
    CHROME_PATH: PRESENT,
    FIREFOX_PATH: PRESENT,
    WEBKIT_DRIVER: PRESENT,
    MINIBROWSER_PATH: PRESENT,
    FFPROBE_PATH: PRESENT,
  };
  return spawnSync("bash", [SCRIPT], { env: { ...process.env, XVFB_RUN: PRESENT, ...all, ...env }, encoding: "utf8" });
}

describe("ready-machine.sh", () => {
  it("does nothing when every browser is there", () => {
    const run = ready({});
    expect(run.status).toBe(0);
    expect(run.stderr).toBe("");
  });

  it("stops at once with the one command to run when it may not install", () => {
    const run = ready({
      CHROME_PATH: "/nonexistent/chromium",
      XVFB_RUN: "/nonexistent/xvfb-run",
      READY_MACHINE_AS: "1000",
    });
    expect(run.status).toBe(1);
    expect(run.stderr).toContain("npm test needs chromium xvfb (Debian packages)");
    expect(run.stderr).toContain("sudo sh -c 'apt-get update && apt-get install -y chromium xvfb'");
  });

  it("names ffmpeg when ffprobe is missing (the recorded files' tags are read with it)", () => {
    const run = ready({ FFPROBE_PATH: "/nonexistent/ffprobe", READY_MACHINE_AS: "1000" });
    expect(run.status).toBe(1);
    expect(run.stderr).toContain("sudo sh -c 'apt-get update && apt-get install -y ffmpeg'");
  });

  it("names WebKit's driver package when the MiniBrowser is missing", () => {
    const run = ready({ MINIBROWSER_PATH: "/nonexistent/MiniBrowser", READY_MACHINE_AS: "1000" });
    expect(run.status).toBe(1);
    expect(run.stderr).toContain("apt-get install -y webkit2gtk-driver'");
  });
});
