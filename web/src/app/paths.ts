// Field paths into the scenario document, as the core names them in its
// errors and the form names its inputs: "load.payload_mass_kg",
// "controls[0].mass_kg", "model.drag.terms[1].froude_exponent".

export type PathKey = string | number;

export function parsePath(path: string): PathKey[] {
  const keys: PathKey[] = [];
  for (const part of path.split('.')) {
    const match = /^([^[\]]*)((?:\[\d+\])*)$/.exec(part);
    if (!match) throw new Error(`bad field path "${path}"`);
    if (match[1]) keys.push(match[1]);
    for (const index of match[2].matchAll(/\[(\d+)\]/g)) keys.push(Number(index[1]));
  }
  return keys;
}

function isContainer(value: unknown): value is Record<PathKey, unknown> {
  return typeof value === 'object' && value !== null;
}

export function getPath(document: unknown, path: string): unknown {
  let node: unknown = document;
  for (const key of parsePath(path)) {
    if (!isContainer(node)) return undefined;
    node = node[key];
  }
  return node;
}

// Sets (or with value undefined deletes) the field, creating objects on the way.
export function setPath(document: Record<string, unknown>, path: string, value: unknown): void {
  const keys = parsePath(path);
  let node: Record<PathKey, unknown> = document;
  for (let i = 0; i < keys.length - 1; ++i) {
    const next = node[keys[i]];
    if (!isContainer(next)) node[keys[i]] = typeof keys[i + 1] === 'number' ? [] : {};
    node = node[keys[i]] as Record<PathKey, unknown>;
  }
  const last = keys[keys.length - 1];
  if (value === undefined) {
    if (Array.isArray(node) && typeof last === 'number') node.splice(last, 1);
    else delete node[last];
  } else {
    node[last] = value;
  }
}

// A JSON object (not null, not a list): what a table row, a drag term or an
// effect must be. A link or an upload may hold anything in its place.
export function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

// A value as a message shows it: null, a list, "text", 5.
export function describeValue(value: unknown): string {
  if (value === null) return 'null';
  if (Array.isArray(value)) return 'a list';
  if (typeof value === 'string') return JSON.stringify(value.length > 40 ? `${value.slice(0, 40)}…` : value);
  if (typeof value === 'object') return 'an object';
  return String(value);
}

export function clone<T>(value: T): T {
  return structuredClone(value);
}
