// Builds the app and the widget once for the whole browser run and serves dist/ on a free local port.

import type { TestProject } from "vitest/node";
import { buildApp, buildWidget, serve } from "./server.ts";

declare module "vitest" {
  export interface ProvidedContext {
    baseURL: string;
  }
}

export default async function setup(project: TestProject): Promise<() => Promise<void>> {
  await buildApp();
  await buildWidget();
  const served = await serve();
  project.provide("baseURL", served.url);
  return () => served.close();
}
