// Loading an example of the library by id: at start (?pattern=<id> or the default) and from the panel.
import { APP_DEFAULT_PARAMS, useOrigami } from '../store.ts';
import { DEFAULT_EXAMPLE_ID, EXAMPLES, loadExampleText } from '../../patterns/exampleLibrary.ts';
import { appEngine } from '../scene/engineContext.tsx';

/** Fold percent an example opens at when its catalogue entry does not say: visibly folding, not flat. */
export const OPENING_FOLD_PERCENT = 60;

export async function loadExampleById(id: string | undefined): Promise<void> {
  let ex;
  try {
    ex = await loadExampleText(id);
  } catch (e) {
    const msg = (e as Error).message;
    useOrigami.getState().setError(msg);
    throw new Error(msg);
  }
  appEngine().load(ex.text, { filename: ex.name, id: ex.id });
  const entry = EXAMPLES.find((e) => e.id === ex.id);
  const store = useOrigami.getState();
  // Each example brings its material: the defaults, plus what it needs (the Kresling tower snaps only with soft creases).
  store.setParams({ ...APP_DEFAULT_PARAMS, ...entry?.params });
  store.setFoldPercent(entry?.defaultFoldPercent ?? OPENING_FOLD_PERCENT);
}

/** The example the page asks for (?pattern=<id>), else the default; an unknown id shows an error and loads the default. */
export async function loadStartPattern(search: string): Promise<void> {
  const wanted = new URLSearchParams(search).get('pattern') ?? undefined;
  try {
    await loadExampleById(wanted ?? DEFAULT_EXAMPLE_ID);
  } catch (e) {
    if (wanted === undefined || wanted === DEFAULT_EXAMPLE_ID) throw e;
    const first = useOrigami.getState().lastError;
    await loadExampleById(DEFAULT_EXAMPLE_ID);
    useOrigami.getState().setError(first);
  }
}
