import { DEFAULT_PARAMS, generate } from "../core/index.ts";

const app = document.getElementById("app");
if (app) app.textContent = `Quintic Loops: length ${generate(DEFAULT_PARAMS, "placeholder").contour.length.toFixed(1)}`;
