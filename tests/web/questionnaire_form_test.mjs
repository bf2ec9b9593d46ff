// The questionnaire's form on the page (runner/web/page/logic.js questionnaireFields),
// under Node's own test runner: each item type as the server sends it
// (runner/web/web_study.cpp QuestionnaireItemJson) becomes the input a participant answers.
import assert from 'node:assert/strict';
import test from 'node:test';

import { questionnaireFields } from '../../runner/web/page/logic.js';

test('a number item is one input with its declared range, and the range in its legend', () => {
  const f = questionnaireFields({ id: 'age', prompt: 'Age', type: 'number', minimum: 18,
                                  maximum: 99, unit: 'years', range: '18 to 99 years' }, 1);
  assert.equal(f.legend, 'Age (18 to 99 years)');
  assert.equal(f.radios, undefined);
  assert.deepEqual([f.input.type, f.input.name, f.input.id, f.input.min, f.input.max],
                   ['number', 'age', 'q1', 18, 99]);
  assert.equal(f.input.required, true);
});

test('a number item that declares no range keeps the prompt and takes 0 to 1000000', () => {
  const f = questionnaireFields({ id: 'age', prompt: 'Age in years', type: 'number', minimum: 0,
                                  maximum: 1000000, unit: '', range: '' }, 0);
  assert.equal(f.legend, 'Age in years');
  assert.deepEqual([f.input.min, f.input.max, f.input.id], [0, 1000000, 'q0']);
});

test('a scale is a radio button per point, each labelled with its point and label', () => {
  const choices = [{ value: '1', text: '1 - none at all' }, { value: '2', text: '2' },
                   { value: '3', text: '3 - expert' }];
  const f = questionnaireFields({ id: 'familiarity', prompt: 'Familiar?', type: 'scale', minimum: 1,
                                  maximum: 3, options: ['1', '2', '3'], choices }, 2);
  assert.equal(f.input, undefined);
  assert.deepEqual(f.radios.map((r) => [r.value, r.text, r.id, r.name, r.type]),
                   [['1', '1 - none at all', 'q2_0', 'familiarity', 'radio'],
                    ['2', '2', 'q2_1', 'familiarity', 'radio'],
                    ['3', '3 - expert', 'q2_2', 'familiarity', 'radio']]);
});

test('a choice item is a radio button per option; without choices, its options', () => {
  const f = questionnaireFields({ id: 'hand', prompt: 'Hand', type: 'choice',
                                  options: ['left', 'right'] }, 0);
  assert.deepEqual(f.radios.map((r) => [r.value, r.text]), [['left', 'left'], ['right', 'right']]);
});

test('a text item is one text input of at most 64 characters', () => {
  const f = questionnaireFields({ id: 'remarks', prompt: 'Remarks', type: 'text', unit: '' }, 3);
  assert.equal(f.legend, 'Remarks');
  assert.deepEqual([f.input.type, f.input.name, f.input.id, f.input.maxLength, f.input.required],
                   ['text', 'remarks', 'q3', 64, true]);
});
