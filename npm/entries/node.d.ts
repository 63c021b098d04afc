// Types of the munav package's Node entry (node.js): the same API as
// munav.js, already initialised.
export * from './munav.js';
export { default } from './munav.js';
