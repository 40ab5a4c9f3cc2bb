// The upload queue's rules: what is refused before sending, how refusals read, how a batch is
// summed up, and what survives a reload.
import test from 'node:test';
import assert from 'node:assert/strict';
import { check_file, plain_reason, summarize, restore, extension_of, model_name_of } from '../../client/web/js/upload_queue.js';

test('files that are no mesh, or empty, are refused before sending', () => {
  assert.equal(check_file({ name: 'chair.OBJ', size: 10 }), null);
  assert.match(check_file({ name: 'notes.txt', size: 10 }).plain, /Not a mesh file/);
  assert.match(check_file({ name: 'noextension', size: 10 }).plain, /Not a mesh file/);
  assert.match(check_file({ name: 'empty.stl', size: 0 }).plain, /empty/);
  assert.equal(extension_of('a.b.GLB'), 'glb');
  assert.equal(model_name_of('chair.v2.obj'), 'chair.v2');
});

test('server refusals read in plain words and keep the server’s code and message', () => {
  const assimp = plain_reason({ status: 400, code: 'bad_input', message: 'Validation failed: aiScene::mNumMeshes is 0' });
  assert.equal(assimp.code, 'bad_input');
  assert.match(assimp.plain, /no triangles/);
  assert.doesNotMatch(assimp.plain, /aiScene/);
  assert.match(assimp.detail, /mNumMeshes/);
  assert.match(plain_reason({ status: 400, code: 'bad_input', message: 'face 1 vertex index 9 out of range' }).plain, /vertex the file does not have/);
  assert.match(plain_reason({ status: 415, code: 'unsupported_format', message: 'x' }).plain, /not a mesh format/);
  assert.match(plain_reason({ status: 413, code: 'too_large', message: '6000000 triangles over the limit' }).plain, /more triangles/);
  assert.match(plain_reason({ status: 503, code: 'unavailable', message: 'queue full' }).plain, /busy/);
  assert.match(plain_reason({ status: 0, code: 'network', message: 'x' }).plain, /could not be reached/);
  assert.match(plain_reason({ status: 404, code: 'not_found', message: 'no job 12' }).plain, /no longer has this upload/);
  assert.match(plain_reason({ status: 400, code: 'bad_input', message: 'cannot read gltf mesh: GLTF: No scene' }).plain, /no triangles/);
  for (const err of [{}, { code: 'bad_input', message: 'something new' }]) assert.ok(plain_reason(err).plain.length > 10);
});

test('a batch summary counts each outcome once', () => {
  const items = ['stored', 'stored', 'duplicate', 'rejected', 'analysing', 'queued', 'interrupted'].map((state) => ({ state }));
  const s = summarize(items);
  assert.deepEqual([s.total, s.stored, s.duplicate, s.rejected, s.active], [7, 2, 1, 2, 2]);
  assert.equal(s.text, '7 files: 2 stored, 1 already in the library, 2 rejected, 2 in progress');
  assert.equal(summarize([{ state: 'stored' }]).text, '1 file: 1 stored');
});

test('after a reload, jobs are followed again and unsent files are marked', () => {
  const restored = restore([
    { key: 'u1', state: 'analysing', job: 4 },
    { key: 'u2', state: 'uploading', job: null },
    { key: 'u3', state: 'queued' },
    { key: 'u4', state: 'stored', job: 2 },
    null, { state: 'stored' },
  ]);
  assert.deepEqual(restored.map((i) => i.state), ['analysing', 'interrupted', 'interrupted', 'stored']);
  assert.match(restored[1].plain, /choose it again/);
  assert.deepEqual(restore('nonsense'), []);
});
