"""Runs the first ```python block of a Markdown file (docs/python.md's example)."""
import re
import sys

text = open(sys.argv[1], encoding="utf-8").read()
blocks = re.findall(r"```python\n(.*?)```", text, re.S)
if not blocks:
    sys.exit(f"{sys.argv[1]}: no ```python block")
exec(compile(blocks[0], sys.argv[1] + " (example)", "exec"), {"__name__": "__main__"})
