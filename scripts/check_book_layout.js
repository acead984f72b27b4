([minImage, chapters]) => {
  const article = document.querySelector('article.bd-article') || document.querySelector('main');
  const result = {wide: [], truncated: [], integer_index: [], snake_case_header: [], raw_repr: [], small_image: [], uncaptioned_image: [], filename_alt: [], unnumbered_table: [], top_link: [], top_link_output: [], bold_glue: [], visible_inputs: []};
  if (!article) return result;
  // Inside a closed <details> (its summary aside) an element is hidden, yet Chromium still lays it out.
  const folded = e => { const d = e.closest('details:not([open])'); return !!d && !e.closest('summary'); };
  const shown = e => { const r = e.getBoundingClientRect(); return r.width > 0 && r.height > 0 && !folded(e) && getComputedStyle(e).visibility !== 'hidden'; };
  const text = e => (e.innerText || e.textContent || '').replace(/\s+/g, ' ').trim();
  const name = e => e.tagName.toLowerCase() + (typeof e.className === 'string' && e.className.trim() ? '.' + e.className.trim().split(/\s+/).slice(0, 2).join('.') : '');
  const describe = e => name(e) + ' "' + (text(e) || e.getAttribute('src') || '').slice(0, 50) + '"';
  // Visible inputs first, with every toggle as the page opens.
  for (const e of article.querySelectorAll('.cell_input')) if (shown(e)) result.visible_inputs.push(describe(e));
  // Then open what a reader can open without revealing hidden code.
  for (const d of article.querySelectorAll('details')) if (!d.classList.contains('above-input')) d.open = true;
  for (const b of article.querySelectorAll('button.toggle-button')) { const t = document.getElementById(b.dataset.target || ''); if (t) t.classList.remove('toggle-hidden'); }
  const inHiddenInput = e => !!e.closest('details.above-input');
  const cs = getComputedStyle(article), box = article.getBoundingClientRect();
  const left = box.left + parseFloat(cs.paddingLeft), right = box.right - parseFloat(cs.paddingRight);
  const wide = [];
  for (const e of article.querySelectorAll('*')) {
    if (inHiddenInput(e) || !shown(e) || e.closest('mjx-assistive-mml')) continue;
    const r = e.getBoundingClientRect(), ox = getComputedStyle(e).overflowX;
    const scrolls = e.scrollWidth > e.clientWidth + 1 && (ox === 'auto' || ox === 'scroll');
    if (scrolls || r.right > right + 1 || r.left < left - 1) wide.push(e);
  }
  for (const e of wide) if (!wide.some(o => o !== e && o.contains(e))) result.wide.push(describe(e) + ' ' + Math.round(Math.max(e.scrollWidth, e.getBoundingClientRect().width)) + ' px > ' + Math.round(right - left) + ' px');
  // Tables: HTML ones anywhere in the article, printed ones in text outputs.
  const truncatedCell = /(\.\.\.|…)$/;
  const snake = /^[a-z][a-z0-9]*(_[a-z0-9]+)+$/;
  for (const t of article.querySelectorAll('table')) {
    if (inHiddenInput(t)) continue;
    const cells = Array.from(t.querySelectorAll('td, th'));
    const cut = cells.filter(c => truncatedCell.test(text(c)));
    if (cut.length) result.truncated.push(cut.length + ' cell(s) of table "' + text(cells[0] || t).slice(0, 30) + '": ' + text(cut[0]).slice(-40));
    const heads = Array.from(t.querySelectorAll('thead th, thead td')).map(text);
    const snakes = heads.filter(h => snake.test(h));
    if (snakes.length) result.snake_case_header.push('table with ' + snakes.slice(0, 3).join(', '));
    const rows = Array.from(t.querySelectorAll('tbody tr')).map(r => r.firstElementChild).filter(Boolean);
    const ints = rows.map(c => text(c)).filter(x => x !== '...' && x !== '…');
    const allInt = ints.length > 0 && ints.every(x => /^\d+$/.test(x));
    const counting = allInt && ints.every((x, i) => Number(x) === i);
    if (allInt && (rows[0].tagName === 'TH' || counting)) result.integer_index.push('table "' + heads.slice(0, 3).join(' | ').slice(0, 60) + '" indexed ' + ints.slice(0, 3).join(', '));
  }
  const reprs = [
    [/\b[A-Z][A-Za-z0-9_]*\((?:[a-z_][a-z0-9_]*=|\[|\()/, 'ClassName('],
    [/<[\w.]+ object at 0x[0-9a-f]+>/, 'object at 0x'],
    [/\bnp\.(?:float|int|bool|str)\w*\(/, 'np.float64('],
    [/\barray\(\[/, 'array('],
    [/\[\s*\[/, 'nested list'],
    [/(?:^|[^\w.\d])[−-]0(?:\.0+)?(?![\d.\w])/, 'negative zero'],
    [/<Figure size \d+x\d+/, '<Figure size'],
  ];
  for (const o of article.querySelectorAll('.cell_output, .output')) {
    if (inHiddenInput(o) || o.parentElement.closest('.cell_output, .output')) continue;
    const raw = o.textContent || '';
    // A cell tagged "verbatim" shows a file or a command's output as it is (TOML arrays, JSON lists).
    const verbatim = o.closest('.tag_verbatim') !== null;
    for (const [pattern, label] of verbatim ? [] : reprs) { const m = raw.match(pattern); if (m) result.raw_repr.push(label + ': "' + raw.slice(Math.max(0, m.index - 15), m.index + 35).replace(/\s+/g, ' ') + '"'); }
    for (const pre of o.querySelectorAll('pre')) {
      const lines = pre.textContent.split('\n');
      const cut = lines.filter(l => /\s(\.\.\.|…)(\s|$)|\w(\.\.\.|…)$/.test(l));
      if (cut.length) result.truncated.push('text output: "' + cut[0].trim().slice(0, 50) + '"');
      const indexed = lines.map(l => l.match(/^(\d+)\s{2,}\S/)).filter(Boolean).map(m => Number(m[1]));
      if (indexed.length >= 2 && indexed[0] === 0 && indexed.every((v, i) => v === i)) {
        result.integer_index.push('printed table "' + lines[0].trim().slice(0, 50) + '"');
        const heads = lines[0].trim().split(/\s+/).filter(h => snake.test(h));
        if (heads.length) result.snake_case_header.push('printed table with ' + heads.slice(0, 3).join(', '));
      }
    }
  }
  for (const img of article.querySelectorAll('img')) {
    if (inHiddenInput(img) || !shown(img)) continue;
    const w = img.getBoundingClientRect().width;
    if (w < minImage) result.small_image.push((img.getAttribute('src') || '').split('/').pop() + ' ' + Math.round(w) + ' px');
  }
  // Citable: every image a numbered figure with a real alt text, every table numbered.
  const fileName = /(^|\/)[\w.-]+\.(png|jpe?g|gif|svg|webp)$|^[0-9a-f]{16,}/i;
  for (const img of article.querySelectorAll('img')) {
    if (inHiddenInput(img)) continue;
    const src = (img.getAttribute('src') || '').split('/').pop();
    const fig = img.closest('figure');
    if (!fig || !fig.querySelector('figcaption .caption-number')) result.uncaptioned_image.push(src);
    const alt = (img.getAttribute('alt') || '').trim();
    if (!alt || fileName.test(alt)) result.filename_alt.push(src + ' alt "' + alt.slice(0, 40) + '"');
  }
  for (const t of article.querySelectorAll('table')) {
    if (inHiddenInput(t) || t.parentElement.closest('table')) continue;
    const own = t.querySelector(':scope > caption .caption-number');
    const wrap = t.closest('.book-table');
    const numbered = own || (wrap && wrap.querySelector(':scope > .caption > .caption-number'));
    if (!numbered) result.unnumbered_table.push('table "' + text(t).slice(0, 50) + '"');
  }
  // A glued number reads as the text around it: myst-nb's stylesheet sets it in bold.
  for (const g of article.querySelectorAll('span.pasted-text')) {
    if (inHiddenInput(g) || !g.parentElement) continue;
    if (getComputedStyle(g).fontWeight !== getComputedStyle(g.parentElement).fontWeight) result.bold_glue.push('"' + text(g.parentElement).slice(0, 40) + '": ' + text(g));
  }
  // Links into another page of the book land on a section, not on the page's top.
  const here = location.pathname.split('/').pop();
  for (const a of article.querySelectorAll('a[href]')) {
    if (a.closest('.toctree-wrapper') || inHiddenInput(a)) continue;
    const url = new URL(a.href, location.href);
    const target = url.pathname.split('/').pop();
    if (url.origin !== location.origin || !target.endsWith('.html') || url.hash || target === here) continue;
    if (chapters.includes(target)) (a.closest('.cell_output, .output') ? result.top_link_output : result.top_link).push(target + ' "' + text(a).slice(0, 40) + '"');
  }
  return result;
}
