// @ts-check
/**
 * The headers every response of the app carries, wherever it is served from:
 * the classroom server (start.mjs) sends them, the tests' static host
 * (tests/browser/static-server.mjs) too, and docs/classroom.md gives them to
 * whoever hosts the static build. The policy forbids inline script, eval and
 * inline style elements; `connect-src 'self'` lets the page reach its own
 * classroom server (ws: and wss: on the same host and port). No frame
 * ancestors are named: a slide deck embeds the app from anywhere.
 */
export const CSP =
  "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data: blob:; font-src 'self' data:; " +
  "connect-src 'self'; object-src 'none'; base-uri 'self'; form-action 'none'";

export const SECURITY_HEADERS = {
  'content-security-policy': CSP,
  'x-content-type-options': 'nosniff',
  'referrer-policy': 'no-referrer',
};
