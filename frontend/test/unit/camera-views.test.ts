import { describe, expect, it } from 'vitest';

import {
  MAX_VIEWS,
  ViewStore,
  nextViewName,
  storageKey,
  viewYaml,
} from '../../src/camera-views.js';

const KITCHEN = { name: 'Kitchen', position: [2, 14, 3], target: [2.5, 9.5, -1] };

/** An in-memory `Storage`. */
function memoryStorage(): Storage & { data: Map<string, string> } {
  const data = new Map<string, string>();
  return {
    data,
    get length() {
      return data.size;
    },
    clear: () => {
      data.clear();
    },
    getItem: (key) => data.get(key) ?? null,
    key: (index) => [...data.keys()][index] ?? null,
    removeItem: (key) => {
      data.delete(key);
    },
    setItem: (key, value) => {
      data.set(key, value);
    },
  };
}

describe('view YAML', () => {
  it('writes a list item that reads back as the view, coordinates in millimetres', () => {
    const yaml = viewYaml({
      name: 'View 1',
      position: [1.23456, -0.0001, 12],
      target: [0.5, 9.25, -3.9999],
    });
    expect(yaml).toBe('- name: View 1\n  position: [1.235, 0, 12]\n  target: [0.5, 9.25, -4]\n');
  });

  it('quotes names YAML would read as something else', () => {
    expect(viewYaml({ ...KITCHEN, name: 'yes' } as never)).toContain('- name: "yes"\n');
    expect(viewYaml({ ...KITCHEN, name: 'a: b' } as never)).toContain('- name: "a: b"\n');
    expect(viewYaml({ ...KITCHEN, name: '2nd floor' } as never)).toContain('"2nd floor"');
  });
});

describe('ViewStore', () => {
  it('saves views per entry under fresh names and deletes them', () => {
    const storage = memoryStorage();
    const store = new ViewStore(storage, 'entry-a');
    expect(store.list()).toEqual([]);
    const first = store.save([1.00049, 2, 3], [0, 0, 0], ['View 1']);
    expect(first).toEqual({ name: 'View 2', position: [1, 2, 3], target: [0, 0, 0] });
    const second = store.save([4, 5, 6], [1, 1, 1], ['View 1']);
    expect(second?.name).toBe('View 3');
    expect(store.list().map((v) => v.name)).toEqual(['View 2', 'View 3']);
    // Another entry's views are kept apart.
    expect(new ViewStore(storage, 'entry-b').list()).toEqual([]);
    expect([...storage.data.keys()]).toEqual([storageKey('entry-a')]);
    store.remove('View 2');
    expect(store.list().map((v) => v.name)).toEqual(['View 3']);
    store.remove('View 3');
    expect(storage.data.size).toBe(0);
  });

  it('reads broken data as no views and survives a storage that throws', () => {
    const storage = memoryStorage();
    storage.setItem(storageKey('e'), '{not json');
    expect(new ViewStore(storage, 'e').list()).toEqual([]);
    storage.setItem(storageKey('e'), JSON.stringify([{ name: 'x' }]));
    expect(new ViewStore(storage, 'e').list()).toEqual([]);
    const failing = {
      getItem: () => {
        throw new Error('denied');
      },
      setItem: () => {
        throw new Error('quota');
      },
      removeItem: () => undefined,
    };
    const store = new ViewStore(failing, 'e');
    expect(store.list()).toEqual([]);
    expect(store.save([1, 2, 3], [0, 0, 0])).toBeUndefined();
    expect(new ViewStore(undefined, 'e').save([1, 2, 3], [0, 0, 0])).toBeUndefined();
  });

  it('stops at the maximum number of views', () => {
    const store = new ViewStore(memoryStorage(), 'e');
    for (let i = 0; i < MAX_VIEWS; i += 1) expect(store.save([i, 1, 1], [0, 0, 0])).toBeDefined();
    expect(store.save([99, 1, 1], [0, 0, 0])).toBeUndefined();
    expect(nextViewName(['View 1', 'View 3'])).toBe('View 2');
  });
});
