// The main thread's side of a worker that answers numbered requests (the GPU settle's finish, the GPU contact list):
// request ids, the pending promises, and what a broken worker does to them. Each reply names its request's id and is
// either the answer or { type: 'error', message }.

export interface Reply {
  id: number;
  type: string;
}

export class RequestWorker<To, From extends Reply, Answer> {
  private worker: Worker | null = null;
  private nextId = 1;
  private readonly pending = new Map<number, { resolve(a: Answer): void; reject(e: Error): void }>();
  /** Set once the worker failed (or was disposed, where sticky): later requests reject at once with it. */
  failure: Error | null = null;

  /**
   * `name` heads the error messages; `answer` reads a reply that is not an error; `onStart` posts what the worker needs
   * before its first request.
   */
  constructor(
    private readonly name: string,
    private readonly make: () => Worker,
    private readonly answer: (m: From) => Answer,
    private readonly onStart: (w: Worker) => void = () => {},
  ) {}

  /** The running worker, started (with onStart) if there is none. */
  start(): Worker {
    if (this.worker) return this.worker;
    const w = this.make();
    w.onmessage = (ev: MessageEvent<From>) => {
      const m = ev.data;
      const p = this.pending.get(m.id);
      if (!p) return;
      this.pending.delete(m.id);
      if (m.type === 'error') p.reject(new Error((m as unknown as { message: string }).message));
      else p.resolve(this.answer(m));
    };
    w.onerror = (ev: ErrorEvent) => {
      ev.preventDefault();
      this.fail(new Error(`${this.name} failed: ${ev.message || 'the script did not load'}`), true);
    };
    w.onmessageerror = () => this.fail(new Error(`${this.name}: a message could not be read`), true);
    this.worker = w;
    this.onStart(w);
    return w;
  }

  /** Posts the message `make(id)` for a new request id; resolves with the answer to it. */
  request(make: (id: number) => To, transfer: Transferable[] = []): Promise<Answer> {
    if (this.failure) return Promise.reject(this.failure);
    const w = this.start();
    const id = this.nextId++;
    return new Promise<Answer>((resolve, reject) => {
      this.pending.set(id, { resolve, reject });
      w.postMessage(make(id), transfer);
    });
  }

  /** Posts a message that expects no reply, starting the worker if needed. */
  post(m: To, transfer: Transferable[] = []): void {
    this.start().postMessage(m, transfer);
  }

  /** Ends the worker; pending requests reject. `sticky`: later ones too. */
  dispose(sticky: boolean): void {
    this.worker?.terminate();
    this.worker = null;
    this.fail(new Error(`${this.name}: disposed`), sticky);
  }

  /** Every pending request rejects with `e`; `sticky`: later ones too (a broken worker is not restarted). */
  private fail(e: Error, sticky: boolean): void {
    if (sticky) {
      this.failure = e;
      this.worker?.terminate();
      this.worker = null;
    }
    for (const p of this.pending.values()) p.reject(e);
    this.pending.clear();
  }
}
