# Keeps the quotes of docs/reproduction.md verbatim: replaces each block between `<!-- output:N -->` and
# `<!-- /output -->` with section N of reproduction/output.txt (0 = the lines before section 1) in a code fence.
#
# Usage: python3 quote_output.py OUTPUT.txt DOC.md   (reproduce.sh runs it; standard library only)
import re
import sys

out_path, doc_path = sys.argv[1], sys.argv[2]
with open(out_path) as f:
    lines = f.read().rstrip("\n").split("\n")

# A section starts at a line "N. Title" followed by a line of '=' (the report's title()).
sections, current, number = {}, [], 0
for i, line in enumerate(lines):
    m = re.match(r"^(\d+)\. ", line)
    if m and i + 1 < len(lines) and re.fullmatch(r"=+", lines[i + 1]):
        sections[number] = current
        current, number = [], int(m.group(1))
    current.append(line)
sections[number] = current


def block(n):
    body = sections[n]
    while body and not body[-1].strip():
        body = body[:-1]
    return "```\n" + "\n".join(body) + "\n```"


with open(doc_path) as f:
    doc = f.read()
pattern = re.compile(r"(<!-- output:(\d+) -->\n)(.*?)(<!-- /output -->)", re.S)
missing = [m.group(2) for m in pattern.finditer(doc) if int(m.group(2)) not in sections]
if missing:
    sys.exit("quote_output.py: no section %s in %s" % (", ".join(missing), out_path))
new = pattern.sub(lambda m: m.group(1) + block(int(m.group(2))) + "\n" + m.group(4), doc)
if new != doc:
    with open(doc_path, "w") as f:
        f.write(new)
