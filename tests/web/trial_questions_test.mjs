// Several questions per trial on the page (runner/web/page/logic.js trialPrompts,
// questionAnswer, trialBody), under Node's own test runner: the prompts in the order the
// server's design lists them (runner/web/web_study.cpp ProtocolJson), each answer's time
// from its own question's onset, and the body POST /api/trial reads (WebStudy::Trial).
import assert from 'node:assert/strict';
import test from 'node:test';

import { questionAnswer, trialBody, trialPrompts } from '../../runner/web/page/logic.js';

test('the prompts are the design\'s questions in their order', () => {
  const design = { kind: 'pairs', question: 'Which has better lip sync?',
                   questions: [{ id: 'lipsync', prompt: 'Which has better lip sync?' },
                               { id: 'realism', prompt: 'Which is more realistic?' },
                               { id: 'liked', prompt: 'Which do you like more?' }] };
  assert.deepEqual(trialPrompts(design),
                   ['Which has better lip sync?', 'Which is more realistic?', 'Which do you like more?']);
});

test('a design of one question asks it once, and the paper\'s asks one without a prompt', () => {
  assert.deepEqual(trialPrompts({ kind: 'xab', question: 'Which is closer to the reference?',
                                  questions: [{ id: 'closer', prompt: 'Which is closer to the reference?' }] }),
                   ['Which is closer to the reference?']);
  assert.deepEqual(trialPrompts({ kind: 'pairs', question: '', questions: [{ id: 'preference', prompt: '' }] }), ['']);
  // A server that sends no questions (older): its one question.
  assert.deepEqual(trialPrompts({ kind: 'pairs', question: 'Which?' }), ['Which?']);
  assert.deepEqual(trialPrompts(undefined), ['']);
});

test('each answer is timed from its own question\'s onset, in seconds, never negative', () => {
  assert.deepEqual(questionAnswer('left', 2250.5, 1000.5), { response: 'left', rt_s: 1.25 });
  assert.deepEqual(questionAnswer('right', 999, 1000), { response: 'right', rt_s: 0 });
});

test('one question: the body is the trial\'s fields with response and rt_s, no further', () => {
  const fields = { session: 3, trial: 7, expression: 'Happy', a_left: true, focus_lost: 0 };
  const body = trialBody(fields, [{ response: 'right', rt_s: 0.8 }]);
  assert.deepEqual(body, { ...fields, response: 'right', rt_s: 0.8 });
  assert.equal('further' in body, false);
  assert.equal('response' in fields, false);  // the fields are not changed
});

test('several questions: the first is response and rt_s, the others further in order', () => {
  const fields = { session: 3, trial: 7, expression: 'Happy', a_left: false };
  const body = trialBody(fields, [questionAnswer('left', 1800, 1000), questionAnswer('right', 2500, 2000),
                                  questionAnswer('left', 3100, 2600)]);
  assert.equal(body.response, 'left');
  assert.equal(body.rt_s, 0.8);
  assert.deepEqual(body.further, [{ response: 'right', rt_s: 0.5 }, { response: 'left', rt_s: 0.5 }]);
  assert.deepEqual(JSON.parse(JSON.stringify(body)), body);  // posted as JSON unchanged
});

test('a body needs the first question\'s answer', () => {
  assert.throws(() => trialBody({ trial: 1 }, []), /first question/);
});
