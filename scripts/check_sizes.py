#!/usr/bin/env python3
"""Size limits of the house: no source file in src/ over 600 lines, no function over 80 lines.

A function is a brace block opened outside any other function whose header (the text since the
previous ';', '{' or '}') has a parameter list and is not a namespace, class, struct, enum or an
initialiser ('= {', a data table). Lines are counted from the header's first line to the closing
brace. Prints every breach and exits 1 if there is one.
Usage: scripts/check_sizes.py [ROOT]   (ROOT defaults to the repository)
"""
import pathlib
import re
import sys

MAX_FILE_LINES, MAX_FUNCTION_LINES = 600, 80
SCOPE = re.compile(r'\b(namespace|class|struct|enum|union)\b')


def strip(text):
    """Blanks out comments and string/char literals, keeping the line structure."""
    out, i, n = [], 0, len(text)
    while i < n:
        if text.startswith('//', i):
            j = text.find('\n', i)
            i = n if j < 0 else j
        elif text.startswith('/*', i):
            j = text.find('*/', i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r'[^\n]', ' ', text[i:j]))
            i = j
        elif text[i] in '"\'':
            q, j = text[i], i + 1
            while j < n and text[j] != q:
                j += 2 if text[j] == '\\' else 1
            out.append(' ' * (min(j, n - 1) - i + 1))
            i = j + 1
        else:
            out.append(text[i])
            i += 1
    return ''.join(out)


def functions(text):
    """(name, first line, line count) of each function definition."""
    code = strip(text)
    stack, header_start, found = [], 0, []  # stack entries: ('scope'|'func'|'block', start line)
    for i, ch in enumerate(code):
        if ch in ';}' and not any(k == 'func' for k, _ in stack):
            header_start = i + 1
        if ch == '{':
            if any(k == 'func' for k, _ in stack):
                stack.append(('block', 0))
                continue
            header = code[header_start:i]
            line = code.count('\n', 0, header_start + len(header) - len(header.lstrip())) + 1
            if SCOPE.search(header.split('(')[0]) or '(' not in header or re.search(r'=\s*$', header):
                stack.append(('scope', line))
            else:
                stack.append(('func', line))
            header_start = i + 1
        elif ch == '}' and stack:
            kind, line = stack.pop()
            if kind == 'func':
                end = code.count('\n', 0, i) + 1
                name = re.findall(r'([~\w:]+)\s*\(', text.splitlines()[line - 1])
                found.append((name[0] if name else '?', line, end - line + 1))
            header_start = i + 1
    return found


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parent.parent)
    breaches = []
    for path in sorted((root / 'src').rglob('*.[ch]pp')):
        text = path.read_text()
        rel = path.relative_to(root)
        lines = text.count('\n')
        if lines > MAX_FILE_LINES:
            breaches.append(f'{rel}: {lines} lines (limit {MAX_FILE_LINES})')
        for name, line, length in functions(text):
            if length > MAX_FUNCTION_LINES:
                breaches.append(f'{rel}:{line}: function {name} is {length} lines (limit {MAX_FUNCTION_LINES})')
    for b in breaches:
        print(b)
    if not breaches:
        print(f'every src file is at most {MAX_FILE_LINES} lines and every function at most {MAX_FUNCTION_LINES}')
    return 1 if breaches else 0


if __name__ == '__main__':
    sys.exit(main())
