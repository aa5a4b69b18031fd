// A typed promise facade over the engine worker. cancel() terminates the
// worker (stopping whatever runs in it) and starts a fresh one; onBusy tells
// the page when a call has been running for longer than busyDelay_ms.
import type { EngineCalls, Method, Request, Response } from './protocol';
import type { DiagnosisProgress } from './types';

interface Pending {
  resolve: (value: unknown) => void;
  reject: (reason: Error) => void;
  onProgress?: (now: DiagnosisProgress) => void;
}

export class CancelledError extends Error {
  constructor() {
    super('cancelled');
    this.name = 'CancelledError';
  }
}

export type BusyListener = (busy: boolean, method: Method | null) => void;

export class EngineClient {
  private worker: Worker;
  private readonly pending = new Map<number, Pending & { method: Method }>();
  private nextId = 1;
  private busyTimer: ReturnType<typeof setTimeout> | null = null;
  private busy = false;

  constructor(
    private readonly onBusy: BusyListener = () => {},
    private readonly busyDelay_ms = 200,
  ) {
    this.worker = this.start();
  }

  call<M extends Method>(method: M, ...args: EngineCalls[M]['args']): Promise<EngineCalls[M]['result']> {
    return this.send(method, args, undefined);
  }

  // A call that reports how far it has come (protocol.ts, progressArgument)
  // to onProgress before it settles.
  callWithProgress<M extends Method>(
    method: M,
    onProgress: (now: DiagnosisProgress) => void,
    ...args: EngineCalls[M]['args']
  ): Promise<EngineCalls[M]['result']> {
    return this.send(method, args, onProgress);
  }

  private send<M extends Method>(
    method: M,
    args: EngineCalls[M]['args'],
    onProgress: ((now: DiagnosisProgress) => void) | undefined,
  ): Promise<EngineCalls[M]['result']> {
    const id = this.nextId++;
    const request: Request<M> = { id, method, args, ...(onProgress ? { progress: true } : {}) };
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve: resolve as (value: unknown) => void, reject, method, onProgress });
      this.watch();
      this.worker.postMessage(request);
    });
  }

  // Stops the running call and every queued one (they reject with
  // CancelledError); later calls go to a new worker.
  cancel(): void {
    this.worker.terminate();
    this.failAll(new CancelledError());
    this.worker = this.start();
  }

  terminate(): void {
    this.worker.terminate();
    this.failAll(new Error('the engine was stopped'));
  }

  private start(): Worker {
    const worker = new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' });
    worker.onmessage = (event: MessageEvent<Response>) => this.settle(event.data);
    worker.onerror = (event: ErrorEvent) => {
      event.preventDefault();
      this.failAll(new Error(`the engine worker failed: ${event.message || 'it did not load'}`));
    };
    return worker;
  }

  private settle(response: Response): void {
    const pending = this.pending.get(response.id);
    if (!pending) return;
    if ('progress' in response) {
      // A call that reports progress is under way: busy from its first
      // report, not only after busyDelay_ms (a first fit faster than that
      // showed "single effects 1/25" under the status's "ready").
      this.busyNow(pending.method);
      pending.onProgress?.(response.progress);
      return;
    }
    this.pending.delete(response.id);
    this.watch();
    if ('failure' in response) pending.reject(new Error(response.failure));
    else pending.resolve(response.result);
  }

  private failAll(error: Error): void {
    for (const pending of this.pending.values()) pending.reject(error);
    this.pending.clear();
    this.watch();
  }

  private busyNow(method: Method): void {
    if (this.busy) return;
    if (this.busyTimer) clearTimeout(this.busyTimer);
    this.busyTimer = null;
    this.busy = true;
    this.onBusy(true, method);
  }

  // Busy after busyDelay_ms with calls outstanding; idle at once when none.
  private watch(): void {
    if (this.pending.size === 0) {
      if (this.busyTimer) clearTimeout(this.busyTimer);
      this.busyTimer = null;
      if (this.busy) {
        this.busy = false;
        this.onBusy(false, null);
      }
      return;
    }
    if (this.busy || this.busyTimer) return;
    this.busyTimer = setTimeout(() => {
      this.busyTimer = null;
      if (this.pending.size === 0) return;
      this.busy = true;
      const first = this.pending.values().next().value;
      this.onBusy(true, first ? first.method : null);
    }, this.busyDelay_ms);
  }
}
