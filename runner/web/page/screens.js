// The page's screens, as the lab runner's: text that waits for a key (or a button's click
// or tap), consent, the device check's refusal, the questionnaire
// (an HTML form with a submit button), and the optional calibrations of the virtual
// chinrest (Li et al. 2020): a credit card's width (85.6 mm) for CSS pixels per mm, and
// the blind spot (13.5 degrees from fixation) for the viewing distance. What the form
// holds per item is logic.js's questionnaireFields.
import { questionnaireFields } from './logic.js';

export const Screens = (() => {
  const screen = () => document.getElementById('screen');

  function show(text) {
    const s = screen();
    s.hidden = false;
    s.textContent = text;
    document.getElementById('pair').hidden = true;
  }

  function el(tag, props, children) {
    const e = Object.assign(document.createElement(tag), props || {});
    for (const c of children || []) e.append(c);
    return e;
  }

  // Shows `text`; resolves with the DOM key pressed (any key, or one of `keys`), or the
  // key of a button clicked or tapped: `buttons` [{label, key}] under the text (default
  // one, Continue, as Enter, where any key goes on; none where only `keys` do).
  function ask(text, keys, buttons) {
    show(text);
    const shown = buttons || (keys ? [] : [{ label: 'Continue', key: 'Enter' }]);
    const row = el('div', { className: 'buttons' });
    for (const b of shown)
      row.append(el('button', { type: 'button', textContent: b.label }));
    if (shown.length) screen().append(row);
    return new Promise((resolve) => {
      const done = (key) => {
        window.removeEventListener('keydown', onKey, true);
        resolve(key);
      };
      const onKey = (e) => {
        if (e.repeat) return;
        if (keys && !keys.includes(e.key)) return;
        e.preventDefault();
        done(e.key);
      };
      [...row.children].forEach((button, i) => button.addEventListener('click', () => done(shown[i].key)));
      window.addEventListener('keydown', onKey, true);
    });
  }

  // The protocol's consent text with "I agree" and "I do not agree"; resolves true or false.
  async function consent(text) {
    const key = await ask(text, ['Y', 'y', 'N', 'n'],
                          [{ label: 'I agree (Y)', key: 'Y' }, { label: 'I do not agree (N)', key: 'N' }]);
    return key.toUpperCase() === 'Y';
  }

  // The end of the road for a browser the device check turned away: its reasons and, when
  // the study has one, the screen-out code (and the link that returns it).
  function screenedOut(reasons, code, url) {
    show('This study cannot run in this browser.\n\n' + reasons.join('\n') + '\n');
    if (code) {
      screen().append('Your code: ', el('div', { className: 'code', textContent: code, id: 'screen-out-code' }));
      if (url) screen().append(el('p', {}, [el('a', { href: url, textContent: 'Return to Prolific', id: 'screen-out-link' })]));
    }
  }

  // The questionnaire: one fieldset per item; resolves with { id: value }.
  function questionnaire(items) {
    const s = screen();
    s.hidden = false;
    s.textContent = '';
    document.getElementById('pair').hidden = true;
    if (!items.length) return Promise.resolve({});
    const form = el('form', { id: 'questionnaire' });
    items.forEach((q, i) => {
      const f = questionnaireFields(q, i);
      const fs = el('fieldset', {}, [el('legend', { textContent: f.legend })]);
      if (f.input) fs.append(el('input', f.input));
      for (const { text, ...radio } of f.radios || []) fs.append(el('label', {}, [el('input', radio), ' ' + text]));
      form.append(fs);
    });
    form.append(el('button', { type: 'submit', textContent: 'Submit', id: 'submit' }));
    s.append(form);
    const first = form.querySelector('input');
    if (first) first.focus();
    return new Promise((resolve) => {
      form.addEventListener('submit', (e) => {
        e.preventDefault();
        const data = new FormData(form), out = {};
        for (const q of items) out[q.id] = String(data.get(q.id));
        resolve(out);
      });
    });
  }

  // Card: arrow keys resize a card outline until it matches a real card; Enter confirms.
  // Returns CSS pixels per mm.
  function cardCalibration() {
    const s = screen();
    show('Hold a credit card (or any card of that size) against the screen.\n' +
         'Use the arrow keys until the outline matches its width, then press Enter.');
    let width = 320;
    const card = el('div', { className: 'card' });
    const size = () => { card.style.width = width + 'px'; card.style.height = (width * 53.98) / 85.6 + 'px'; };
    size();
    s.append(card);
    return new Promise((resolve) => {
      const onKey = (e) => {
        const step = { ArrowRight: 2, ArrowUp: 10, ArrowLeft: -2, ArrowDown: -10 }[e.key];
        if (step) { e.preventDefault(); width = Math.min(2000, Math.max(80, width + step)); size(); }
        if (e.key === 'Enter') {
          window.removeEventListener('keydown', onKey, true);
          resolve(width / 85.6);
        }
      };
      window.addEventListener('keydown', onKey, true);
    });
  }

  // Blind spot: a dot moves left from a fixation square; with the right eye closed and
  // the left on the square, Space when the dot vanishes. Three sweeps, the mean distance.
  async function blindSpot(pxPerMm) {
    const distances = [];
    for (let sweep = 0; sweep < 3; ++sweep) {
      show('Close your right eye and look at the black square with your left eye.\n' +
           'Press Space the moment the red dot disappears. (' + (sweep + 1) + ' of 3)');
      const s = screen();
      const fixX = window.innerWidth * 0.85, y = window.innerHeight * 0.6;
      const fix = el('div', { className: 'fix' });
      fix.style.left = fixX + 'px';
      fix.style.top = y + 'px';
      const dot = el('div', { className: 'dot' });
      dot.style.top = y + 'px';
      s.append(fix, dot);
      const px = await new Promise((resolve) => {
        let x = fixX - 60, raf = 0;
        const move = () => { x -= 1.5; dot.style.left = x + 'px'; raf = x > 0 ? requestAnimationFrame(move) : 0; };
        const onKey = (e) => {
          if (e.key !== ' ') return;
          e.preventDefault();
          cancelAnimationFrame(raf);
          window.removeEventListener('keydown', onKey, true);
          resolve(fixX - x);
        };
        window.addEventListener('keydown', onKey, true);
        move();
      });
      distances.push(px / pxPerMm / Math.tan((13.5 * Math.PI) / 180) / 10);  // cm
    }
    return distances.reduce((a, b) => a + b, 0) / distances.length;
  }

  return { show, ask, consent, screenedOut, questionnaire, cardCalibration, blindSpot };
})();
