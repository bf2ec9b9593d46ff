import { ratingChoices } from './logic.js';

// The rating screen of a rating trial (ITU-T P.910's ACR and DCR, or a slider): every
// question of the design with its scale, answered by click, tap or keys (a categorical
// scale's digits; a slider's arrow keys once it has focus, as an <input type=range> takes
// them), "Play again" and "Submit" (open once every question has a value). Resolves with
// { again: true } for another play, or { ratings: [{value, first_move_s, submit_s}] },
// times in s from the screen's onset (performance.now()).
export function rateScreen(questions, previous) {
  const screen = document.getElementById('screen');
  screen.hidden = false;
  screen.textContent = '';
  document.getElementById('pair').hidden = true;
  const onset = performance.now();
  const values = questions.map((q, i) => (previous ? previous[i].value : null));
  const moved = questions.map((q, i) => (previous ? previous[i].first_move_s : null));
  const el = (tag, props, kids) => { const e = Object.assign(document.createElement(tag), props || {}); for (const k of kids || []) e.append(k); return e; };
  const submit = el('button', { type: 'button', textContent: 'Submit', id: 'rating-submit' });
  const again = el('button', { type: 'button', textContent: 'Play again', id: 'rating-again' });
  const ready = () => { submit.disabled = values.some((v) => v === null); };
  const set = (i, v) => {
    values[i] = v;
    if (moved[i] === null) moved[i] = (performance.now() - onset) / 1000;
    ready();
  };
  const keyed = [];  // per question, for categorical ones: key -> value
  const form = el('div', { className: 'rating' });
  questions.forEach((q, i) => {
    const c = ratingChoices(q.scale);
    const box = el('fieldset', { className: 'rating-question' }, [el('legend', { textContent: q.prompt })]);
    if (c.slider) {
      const input = el('input', { type: 'range', min: c.slider.min, max: c.slider.max, step: 'any',
                                  id: 'rating-' + q.id, name: q.id });
      input.value = values[i] === null ? (c.slider.min + c.slider.max) / 2 : values[i];
      input.addEventListener('input', () => set(i, Number(input.value)));
      box.append(el('div', { className: 'slider' }, [el('span', { textContent: c.slider.low }), input,
                                                       el('span', { textContent: c.slider.high })]));
      keyed.push(null);
    } else {
      const keys = {};
      for (const p of c.points) {
        const b = el('button', { type: 'button', className: 'point', textContent: (p.key ? p.key + '  ' : '') + p.label });
        b.dataset.value = String(p.value);
        b.addEventListener('click', () => { set(i, p.value); mark(box, b); });
        if (values[i] === p.value) b.classList.add('chosen');
        if (p.key) keys[p.key] = [p.value, b];
        box.append(b);
      }
      keyed.push(keys);
    }
    form.append(box);
  });
  form.append(el('div', { className: 'buttons' }, [again, submit]));
  screen.append(form);
  ready();
  return new Promise((resolve) => {
    const done = (out) => { window.removeEventListener('keydown', onKey, true); resolve(out); };
    // Digits answer the first categorical question still open (all of them: the first).
    const onKey = (e) => {
      if (e.repeat) return;
      if (e.key === 'Enter' && !submit.disabled) { e.preventDefault(); submit.click(); return; }
      const i = keyed.findIndex((k, j) => k && k[e.key] && values[j] === null);
      const j = i >= 0 ? i : keyed.findIndex((k) => k && k[e.key]);
      if (j < 0) return;
      e.preventDefault();
      const [value, b] = keyed[j][e.key];
      set(j, value);
      mark(b.parentElement, b);
    };
    window.addEventListener('keydown', onKey, true);
    again.addEventListener('click', () => done({ again: true, previous: values.map((v, i) => ({ value: v, first_move_s: moved[i] })) }));
    submit.addEventListener('click', () => {
      const at = (performance.now() - onset) / 1000;
      done({ ratings: values.map((v, i) => ({ value: v, ...(moved[i] === null ? {} : { first_move_s: Math.min(moved[i], at) }), submit_s: at })) });
    });
  });
}

function mark(box, chosen) {
  for (const b of box.querySelectorAll('button.point')) b.classList.toggle('chosen', b === chosen);
}
