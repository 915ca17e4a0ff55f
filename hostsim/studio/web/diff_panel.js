// The diff of the edited text against the file as loaded (on disk, when served), or against
// that file as the writer prints it (a structural edit rewrites the text, dropping comments, so
// this shows only what was edited), and saving: through the server's safe write when the page is
// served, as a download otherwise.
'use strict';
window.Studio = window.Studio || {};

Studio.diffPanel = (function() {
  let summaryEl, viewEl, baseSel, saveButton, downloadLink, resultEl, cb, blobUrl = null;

  function init(callbacks) {
    cb = callbacks;
    summaryEl = document.getElementById('diff-summary');
    baseSel = document.getElementById('diff-base');
    baseSel.addEventListener('change', () => cb.onBase());
    viewEl = document.getElementById('diff-view');
    saveButton = document.getElementById('save-button');
    downloadLink = document.getElementById('download-link');
    resultEl = document.getElementById('save-result');
    saveButton.addEventListener('click', () => cb.onSave());
  }

  // rewrittenDisk: the disk text as the writer prints it in the current format (null: unknown).
  function render(fileName, diskText, rewrittenDisk, currentText, canSave) {
    const rewritten = baseSel.value === 'rewritten' && rewrittenDisk !== null;
    const d = Studio.lineDiff(rewritten ? rewrittenDisk : diskText, currentText, 2);
    const against = rewritten ? `${fileName} as the writer prints it` : fileName;
    summaryEl.textContent = d.hunks.length === 0 ?
        `no changes against ${against}` :
        `against ${against}: ${d.added} lines added, ${d.removed} removed, in ${
            d.hunks.length} hunks`;
    viewEl.replaceChildren();
    for (const h of d.hunks) {
      const head = document.createElement('span');
      head.className = 'diff-hunk';
      head.textContent = `@@ -${h.startA} +${h.startB} @@\n`;
      viewEl.appendChild(head);
      for (const l of h.lines) {
        const span = document.createElement('span');
        span.className = l.op === '+' ? 'diff-add' : l.op === '-' ? 'diff-del' : 'diff-same';
        span.textContent = `${l.op} ${l.text}\n`;
        viewEl.appendChild(span);
      }
    }
    saveButton.disabled = !canSave || currentText === diskText;
    saveButton.title = canSave ? '' : 'Opened as a file: save with the download link';
    if (blobUrl) URL.revokeObjectURL(blobUrl);
    blobUrl = URL.createObjectURL(new Blob([currentText], {type: 'text/plain'}));
    downloadLink.href = blobUrl;
    downloadLink.download = fileName;
  }

  function showResult(ok, message) {
    resultEl.className = ok ? 'save-ok' : 'save-refused';
    resultEl.textContent = message;
  }

  return {init, render, showResult};
})();
