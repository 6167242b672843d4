// dist/ served under a sub-path (e.g. /some/sub/path/), as a real host might, with chosen pages
// behind a strict Content-Security-Policy.

export { serveUnder, type LoggedServer as SubpathServer, type ServeOptions as SubpathOptions } from "./server.ts";

/** A strict policy for embedding pages: only the site's own files, no inline code or styles. */
export const STRICT_CSP = "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data: blob:";
