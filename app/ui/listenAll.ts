// DOM event listeners added as one group, so that an effect's clean-up removes exactly what it added.

/** Target, event type, handler (typed for its event) and the options it is added with. */
export type Listener = readonly [target: EventTarget, type: string, handler: (e: never) => void, options?: AddEventListenerOptions];

/** Adds each listener; the function returned removes them all, with the same capture flags. */
export function listenAll(listeners: readonly Listener[]): () => void {
  for (const [target, type, handler, options] of listeners) target.addEventListener(type, handler as EventListener, options);
  return () => {
    for (const [target, type, handler, options] of listeners) target.removeEventListener(type, handler as EventListener, options);
  };
}
