// The public API of app/fold: a plain list of re-exports (each module's owner adds its line).
export * from './types.ts';
export * from './parseFold.ts';
export * from './validate.ts';
export * from './format.ts';
export * from './import.ts';
export * from './exportFold.ts';
