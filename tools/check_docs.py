#!/usr/bin/env python3
"""check_docs.py - make check-docs: the docs say what antjam does.

Usage: python3 tools/check_docs.py [FILE.md ...]
  (default: README.md, docs/*.md and results/**/README.md)

Three kinds of check, one line each ("ok - ..." or "FAIL - ..."), then
"docs: N passed, M failed" (docs/testing.md says how to write for them):

- A fenced code block whose info string is `console` is run by cram3: its
  `$ ` lines are commands (a `> ` line right after one continues it), the
  lines after a command its exact output, with cram's ` (glob)` and ` (re)`
  line suffixes for what varies, and `[N]` for a non-zero exit status. Each
  block starts at the repository's root with build/host on PATH, in bash.
- A fenced block right after a line `<!-- file: PATH -->` must be the
  text of PATH, so that a program shown whole is the one the tests build.
- Every relative link and image of a file resolves to a file or directory,
  and a `#anchor` into a Markdown file to one of its headings.

The blocks become build/docs/*.t; cram3 leaves a failed one's output beside
it as .t.err.
"""
import glob
import os
import re
import shutil
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), '..'))
OUT = os.path.join(ROOT, 'build', 'docs')

FENCE = re.compile(r'^( {0,3}|\s*)(`{3,}|~{3,})\s*([^\s`]*)')
FILE_MARK = re.compile(r'^\s*<!--\s*file:\s*(\S+)\s*-->\s*$')
HEADING = re.compile(r'^ {0,3}(#{1,6})\s+(.*?)\s*#*\s*$')
INLINE_LINK = re.compile(r'!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+"[^"]*")?\s*\)')
REF_LINK = re.compile(r'^\s{0,3}\[[^\]]+\]:\s*<?(\S+?)>?(?:\s+.*)?$')
HTML_LINK = re.compile(r'\b(?:src|href)\s*=\s*"([^"]+)"')
CODE_SPAN = re.compile(r'(`+)(?:(?!\1).)+?\1')

passed = 0
failed = 0


def ok(name):
    global passed
    passed += 1
    print('ok - ' + name)


def fail(name, detail=''):
    global failed
    failed += 1
    print('FAIL - ' + name)
    for line in detail.rstrip('\n').split('\n') if detail else []:
        print('  ' + line)


def parse(path):
    """The file's fenced blocks, as (line number, info, lines, marked file),
    and its lines outside them, as (line number, text)."""
    blocks, prose = [], []
    with open(path, encoding='utf-8') as f:
        lines = f.read().split('\n')
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            prose.append((i + 1, lines[i]))
            i += 1
            continue
        indent, fence, info = len(m.group(1)), m.group(2), m.group(3)
        start = i
        body = []
        i += 1
        close = re.compile(r'^\s*' + re.escape(fence[0]) + '{' + str(len(fence)) + r',}\s*$')
        while i < len(lines) and not close.match(lines[i]):
            line = lines[i]
            body.append(line[indent:] if line[:indent].strip() == '' else line.lstrip())
            i += 1
        i += 1
        mark = None
        j = start - 1
        while j >= 0 and lines[j].strip() == '':
            j -= 1
        if j >= 0:
            fm = FILE_MARK.match(lines[j])
            if fm:
                mark = fm.group(1)
        blocks.append((start + 1, info, body, mark))
    return blocks, prose


def unquote(line):
    """An output line that begins "> " in a form cram does not take for a
    command's continuation and that matches the same text."""
    if line.endswith(' (re)'):
        return '\\' + line
    if line.endswith(' (esc)'):
        return '\\x3e' + line[1:]
    if line.endswith(' (glob)'):
        pattern = ''
        i, text = 0, line[:-len(' (glob)')]
        while i < len(text):  # cram's glob: * and ?; a backslash escapes them or itself
            c = text[i]
            if c == '\\' and text[i + 1:i + 2] in ('*', '?', '\\'):
                pattern += re.escape(text[i + 1])
                i += 1
            else:
                pattern += {'*': '.*', '?': '.'}.get(c, re.escape(c))
            i += 1
        return pattern + ' (re)'
    return '\\x3e' + line[1:].replace('\\', '\\\\') + ' (esc)'


def cram_text(body):
    """A console block as a cram test, or None and the reason it is not one."""
    out = ['  $ cd "$DOCS_ROOT" && export PATH="$DOCS_ROOT/build/host:$PATH"']
    last_cmd = False
    commands = 0
    for n, line in enumerate(body, 1):
        if line.startswith('$ ') or line == '$':
            out.append('  $ ' + line[2:])
            last_cmd = True
            commands += 1
        elif last_cmd and (line.startswith('> ') or line == '>'):
            out.append('  > ' + line[2:])
        elif commands == 0:
            return None, 'line %d: output before the first "$ " command' % n
        else:
            out.append('  ' + (line if not line.startswith('> ') else unquote(line)))
            last_cmd = False
    if commands == 0:
        return None, 'no "$ " command in it'
    return '\n'.join(out) + '\n', commands


def slug_of(text, seen):
    """The anchor GitHub gives a heading of this text."""
    text = re.sub(r'!?\[([^\]]*)\]\([^)]*\)', r'\1', text)
    s = re.sub(r'[^\w\- ]', '', text.strip().lower()).replace(' ', '-')
    n = seen.get(s, 0)
    seen[s] = n + 1
    return s if n == 0 else '%s-%d' % (s, n)


anchors_cache = {}


def anchors(path):
    if path not in anchors_cache:
        seen = {}
        _, prose = parse(path)
        anchors_cache[path] = {slug_of(m.group(2), seen) for m in
                               (HEADING.match(t) for _, t in prose) if m}
    return anchors_cache[path]


def links(prose):
    after_break = True  # a reference definition cannot go on a paragraph
    for n, text in prose:
        bare = CODE_SPAN.sub('', text)
        found = [m.group(1) for m in INLINE_LINK.finditer(bare)]
        found += [m.group(1) for m in HTML_LINK.finditer(bare)]
        m = REF_LINK.match(bare)
        if m and after_break:
            found.append(m.group(1))
        after_break = text.strip() == '' or bool(m and after_break)
        for target in found:
            yield n, target


def check_links(rel, prose):
    """Every relative link of the file resolves; the problems, one a line."""
    bad = []
    count = 0
    here = os.path.dirname(os.path.join(ROOT, rel))
    for n, target in links(prose):
        if re.match(r'^[a-zA-Z][a-zA-Z0-9+.-]*:', target):
            continue  # http:, https:, mailto:: not this check's
        count += 1
        path, _, anchor = target.partition('#')
        if path == '':
            dest = os.path.join(ROOT, rel)
        elif path.startswith('/'):
            dest = os.path.join(ROOT, path.lstrip('/'))
        else:
            dest = os.path.normpath(os.path.join(here, path))
        if not os.path.exists(dest):
            bad.append('%s:%d: %s: no such file' % (rel, n, target))
        elif anchor and dest.endswith('.md') and anchor not in anchors(dest):
            bad.append('%s:%d: %s: no heading #%s in %s' %
                       (rel, n, target, anchor, os.path.relpath(dest, ROOT)))
    return count, bad


def default_files():
    files = ['README.md'] + sorted(glob.glob('docs/*.md', root_dir=ROOT))
    files += sorted(glob.glob('results/**/README.md', root_dir=ROOT, recursive=True))
    return files


def main(argv):
    files = argv or default_files()
    shutil.rmtree(OUT, ignore_errors=True)
    os.makedirs(OUT)
    tests = []  # (name, .t path)
    for rel in files:
        if not os.path.isfile(os.path.join(ROOT, rel)):
            fail('%s: no such file' % rel)
            continue
        blocks, prose = parse(os.path.join(ROOT, rel))
        for line, info, body, mark in blocks:
            where = '%s:%d' % (rel, line)
            if mark:
                path = os.path.join(ROOT, mark)
                want = open(path, encoding='utf-8').read() if os.path.isfile(path) else None
                name = '%s: the block is %s' % (where, mark)
                if want is None:
                    fail(name, 'no such file')
                elif '\n'.join(body) + '\n' != want:
                    fail(name, 'the block and the file differ')
                else:
                    ok(name)
            if info != 'console':
                continue
            text, commands = cram_text(body)
            if text is None:
                fail('%s: console block' % where, commands)
                continue
            t = os.path.join(OUT, '%s-%d.t' % (rel.replace('/', '_'), line))
            with open(t, 'w', encoding='utf-8') as f:
                f.write(text)
            tests.append(('%s: console block, %d command%s' %
                          (where, commands, '' if commands == 1 else 's'), t))
        count, bad = check_links(rel, prose)
        name = '%s: %d relative link%s' % (rel, count, ' resolves' if count == 1 else 's resolve')
        if bad:
            fail(name, '\n'.join(bad))
        else:
            ok(name)
    if tests:
        env = {k: v for k, v in os.environ.items()
               if k not in ('MAKEFLAGS', 'MFLAGS', 'MAKELEVEL', 'MAKEOVERRIDES')}
        env['DOCS_ROOT'] = ROOT
        run = subprocess.run(['cram3', '--shell=/bin/bash'] +
                             [os.path.basename(t) for _, t in tests],
                             cwd=OUT, env=env, stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True)
        diffs = run.stdout
        for name, t in tests:
            if os.path.exists(t + '.err'):
                base = os.path.basename(t)
                # this test's part of cram's diffs: from its "--- " line on
                part = re.search(r'^--- %s\n.*?(?=^--- |^# Ran |\Z)' % re.escape(base),
                                 diffs, re.M | re.S)
                diff = re.sub(r'^[.!s]+\n', '', part.group(0) if part else '', flags=re.M)
                fail(name, diff +
                     '(its output: %s.err)' % os.path.relpath(t, ROOT))
            else:
                ok(name)
        if run.returncode not in (0, 1):
            fail('cram3 exited with status %d' % run.returncode, diffs)
    print('docs: %d passed, %d failed' % (passed, failed))
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
