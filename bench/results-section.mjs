// Replaces one "## Heading" section of bench/RESULTS.md, shared by bench/quality and bench/speed.
// Hand-written notes under a "### " heading that starts with `keepNotesFrom` stay below the new
// section.
import fs from 'node:fs';
import path from 'node:path';

export function replaceResultsSection(repo, heading, section, keepNotesFrom = null) {
  const resultsPath = path.join(repo, 'bench', 'RESULTS.md');
  let text = fs.existsSync(resultsPath)
    ? fs.readFileSync(resultsPath, 'utf8')
    : '# Benchmark results\n\n';
  const start = text.search(new RegExp(`^## ${heading}\\s*$`, 'm'));
  if (start >= 0) {
    const rest = text.slice(start + 1);
    const next = rest.search(/^## /m);
    const end = next >= 0 ? start + 1 + next : text.length;
    let notes = '';
    if (keepNotesFrom) {
      const old = text.slice(start, end);
      const notesAt = old.search(new RegExp(`^### ${keepNotesFrom}`, 'm'));
      if (notesAt >= 0) notes = old.slice(notesAt).replace(/\s*$/, '\n') + '\n';
    }
    text = text.slice(0, start) + section + '\n' + notes + text.slice(end);
  } else {
    text = text.replace(/\s*$/, '\n\n') + section;
  }
  fs.writeFileSync(resultsPath, text.replace(/\s*$/, '\n'));
  return resultsPath;
}
