// @ts-check
/**
 * The low-end profile's network: 1.6 Mbit/s down and 750 kbit/s up at 150 ms latency, a school's shared connection
 * (CDP's `Network.emulateNetworkConditions`). The bench's low-end profile and the browser tests of the slow-network
 * preloads use it.
 */
export const SLOW_NETWORK = {
  offline: false,
  latency: 150,
  downloadThroughput: 1.6e6 / 8,
  uploadThroughput: 0.75e6 / 8,
};

/**
 * Put the page of `cdp` (a CDP session) on the slow network.
 * @param {{ send(method: string, params?: object): Promise<unknown> }} cdp
 */
export async function onSlowNetwork(cdp) {
  await cdp.send('Network.enable');
  await cdp.send('Network.emulateNetworkConditions', SLOW_NETWORK);
}
