/**
 * Connections to Redis (REDIS=host:port, docs/classroom.md) that say what is
 * wrong in words: whether Redis answers at all is asked once at the start, and
 * a connection that loses it later says so once, and once more when it is back,
 * instead of ioredis's "Unhandled error event" on every retry.
 */
import RedisClient from 'ioredis';

/** The connections to each Redis (host:port) that have lost it: the outage is said when the first does, its end when all are back. */
const lost = new Map();

/** A connection to Redis; `log` hears each outage of that Redis once, and its end. */
export function redisClient({ host, port }, log, options = {}) {
  const client = new RedisClient({ host, port, ...options });
  const where = `${host}:${port}`;
  const down = lost.get(where) ?? lost.set(where, new Set()).get(where);
  client.on('error', (e) => {
    if (down.has(client)) return;
    if (down.size === 0) log(`classroom: Redis at ${where} does not answer (${e.code ?? e.message}); trying again.`);
    down.add(client);
  });
  client.on('ready', () => {
    if (!down.delete(client)) return;
    if (down.size === 0) log(`classroom: Redis at ${where} answers again.`);
  });
  client.on('end', () => down.delete(client));
  return client;
}

/** Resolves when Redis answers a PING; rejects with what to do when it does not (within `timeoutMs`). */
export async function checkRedis({ host, port }, timeoutMs = 3000) {
  const client = new RedisClient({
    host,
    port,
    lazyConnect: true,
    connectTimeout: timeoutMs,
    maxRetriesPerRequest: 0,
    retryStrategy: () => null,
  });
  let cause = null;
  client.on('error', (e) => (cause ??= e)); // (the rejection below says it)
  try {
    await client.connect();
    await client.ping();
  } catch (e) {
    throw new Error(
      `Redis at ${host}:${port} does not answer (${(cause ?? e).code ?? (cause ?? e).message}). ` +
        'Start redis-server there, or leave REDIS unset to keep the classes in a folder.',
    );
  } finally {
    client.disconnect();
  }
}
