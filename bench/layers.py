#!/usr/bin/python3
"""layers.py -- the include graph and the call graph of bench/'s files; exits 1 when either has a cycle.

Include graph: a file -> the bench/ headers it includes. Call graph: a .cpp -> the .cpp that
defines something it names from a header it sees (its includes, transitively): a free function
the header declares, or a method of a class the header declares, defined at column 0 as
`name(` or `Class::name(`. Names are matched as words, so the call graph can only claim too
many edges, never too few: no cycle in it means none among the real calls.

usage: /usr/bin/python3 bench/layers.py [DIR] [--dot]   (DIR: default this script's directory)
"""
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
CLASS = re.compile(r'^\s*(?:struct|class)\s+(\w+)\b[^;]*$')
CALLED = re.compile(r'\b(\w+)\s*\(')
FREE_DECL = re.compile(r'^(?!typedef|using|#|namespace|template|\}|//)[A-Za-z_\[][^=;{}]*?\b(\w+)\s*(?:\([^;]*\))?\s*(?:const\s*)?;')
METHOD_DEF = re.compile(r'\b(\w+)::(\w+)\s*\(')
FREE_DEF = re.compile(r'^(?!#|\s|\}|//|namespace|typedef|using)[^;(]*?\b(\w+)\s*\(')
WORD = re.compile(r'\b\w+\b')


def read(path):
    with open(path, encoding='utf-8') as f:
        return f.read().split('\n')


def joined(lines):
    """The lines, a declaration's continuation lines (inside open parentheses) joined to its first."""
    out, pending = [], None
    for line in lines:
        pending = line if pending is None else pending + ' ' + line.strip()
        if pending.count('(') <= pending.count(')'):
            out.append(pending)
            pending = None
    return out + ([pending] if pending is not None else [])


def declarations(lines):
    """The names a header declares: free functions, and (class, method) pairs."""
    methods, free = set(), set()
    depth, current = 0, []
    for line in joined(lines):
        code = line.split('//')[0]
        m = CLASS.match(code)
        if m and '{' in code:
            current.append((m.group(1), depth))
        elif current and depth > current[-1][1]:
            if depth == current[-1][1] + 1:
                methods.update((current[-1][0], n) for n in CALLED.findall(code))
        elif not line.startswith(' '):
            m = FREE_DECL.match(code)
            if m:
                free.add(m.group(1))
        depth += code.count('{') - code.count('}')
        while current and depth <= current[-1][1]:
            current.pop()
    return methods, free


def definitions(lines):
    """The (class, method) pairs and free functions a .cpp defines at column 0."""
    methods, free = set(), set()
    for line in joined(lines):
        if line.startswith(' ') or line.rstrip().endswith(';'):
            continue
        m = METHOD_DEF.search(line)
        if m:
            methods.add((m.group(1), m.group(2)))
            continue
        m = FREE_DEF.match(line)
        if m:
            free.add(m.group(1))
    return methods, free


def graphs(root):
    files = sorted(f for f in os.listdir(root) if f.endswith(('.hpp', '.cpp')))
    text = {f: read(os.path.join(root, f)) for f in files}
    includes = {f: sorted({m.group(1) for m in map(INCLUDE.match, text[f]) if m and m.group(1) in text})
                for f in files}

    def seen(f, acc=None):
        acc = set() if acc is None else acc
        for h in includes[f]:
            if h not in acc:
                acc.add(h)
                seen(h, acc)
        return acc

    cpps = [f for f in files if f.endswith('.cpp')]
    decl = {h: declarations(text[h]) for h in files if h.endswith('.hpp')}
    defs = {c: definitions(text[c]) for c in cpps}
    words = {c: set(WORD.findall('\n'.join(l.split('//')[0] for l in text[c]))) for c in cpps}
    calls = {c: set() for c in cpps}
    for c in cpps:
        for h in seen(c):
            methods, free = decl[h]
            for d in cpps:
                if d == c:
                    continue
                dm, df = defs[d]
                names = {n for cls, n in dm & methods} | (df & free)
                if names & words[c]:
                    calls[c].add(d)
    return includes, calls


def cycle(edges):
    state, stack = {}, []

    def visit(n):
        state[n] = 1
        stack.append(n)
        for d in sorted(edges[n]):
            if state.get(d) == 1:
                return stack[stack.index(d):] + [d]
            if d not in state:
                c = visit(d)
                if c:
                    return c
        state[n] = 2
        stack.pop()
        return None

    for n in sorted(edges):
        if n not in state:
            c = visit(n)
            if c:
                return c
    return None


def main():
    args = [a for a in sys.argv[1:] if not a.startswith('--')]
    root = args[0] if args else os.path.dirname(os.path.abspath(__file__))
    includes, calls = graphs(root)
    bad = 0
    for title, edges in (('includes', includes), ('calls', calls)):
        if '--dot' in sys.argv:
            print(f'digraph {title} {{')
            for n in sorted(edges):
                for d in sorted(edges[n]):
                    print(f'  "{n}" -> "{d}";')
            print('}')
        else:
            print(f'{title}:')
            for n in sorted(edges):
                print(f'  {n:22} -> {", ".join(sorted(edges[n])) or "-"}')
        c = cycle(edges)
        print(f'{title}: CYCLE ' + ' -> '.join(c) if c else f'{title}: no cycle')
        bad |= c is not None
    return 1 if bad else 0


if __name__ == '__main__':
    sys.exit(main())
