// The engine worker: loads the WebAssembly core once and runs one call per
// message. Columns go back as transferred Float64Arrays (no copy).
/// <reference lib="webworker" />
import createAscent from '../generated/ascent.mjs';
import wasmUrl from '../generated/ascent.wasm?url';
import { progressArgument, type Request, type Response } from './protocol';

declare const self: DedicatedWorkerGlobalScope;

// The bytes are fetched here and handed over as wasmBinary: emscripten 3.1.6
// does not see a module worker as a worker, and its own fallback fails.
const engine = fetch(wasmUrl)
  .then((response) => {
    if (!response.ok) throw new Error(`${wasmUrl}: HTTP ${response.status}`);
    return response.arrayBuffer();
  })
  .then((wasmBinary) => createAscent({ wasmBinary }));

// A simulation's columns, and those of the flight up to a model failure.
function transferables(result: unknown): Transferable[] {
  type Run = { columns?: Record<string, Float64Array>; partial?: Run } | null;
  const columns = (run: Run): Transferable[] => (run?.columns ? Object.values(run.columns).map((column) => column.buffer) : []);
  return [...columns(result as Run), ...columns((result as Run)?.partial ?? null)];
}

// Trailing undefined arguments are dropped: embind picks an overload by the
// number of arguments.
function trimmed(args: readonly unknown[]): unknown[] {
  const list = [...args];
  while (list.length && list[list.length - 1] === undefined) list.pop();
  return list;
}

self.onmessage = async (event: MessageEvent<Request>) => {
  const { id, method, args, progress } = event.data;
  let response: Response;
  let transfer: Transferable[] = [];
  try {
    const module = (await engine) as unknown as Record<string, unknown>;
    const call = module[method];
    if (typeof call !== 'function') throw new Error(`this build of the engine has no ${method}()`);
    const at = progressArgument[method];
    // The arguments before the callback as given (undefined where left out), then the callback.
    const list =
      progress && at !== undefined
        ? [...Array.from({ length: at }, (_, i) => (args as readonly unknown[])[i]), (now: unknown) => self.postMessage({ id, progress: now } as Response)]
        : trimmed(args);
    const result: unknown = (call as (...a: unknown[]) => unknown)(...list);
    response = { id, result };
    transfer = transferables(result);
  } catch (error) {
    response = { id, failure: error instanceof Error ? error.message : String(error) };
  }
  self.postMessage(response, transfer);
};
