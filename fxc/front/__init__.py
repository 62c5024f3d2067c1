"""The front of the pipeline: source text -> AST.

Takes: a file name (or text), `-D` defines, include folders, an optional `--root`.  Gives: a
`fxc.source.Unit` (the preprocessed text with its source map) and a `syntax.ast.TranslationUnit`
whose nodes carry spans; problems are diagnostics (X1500-X1519 preprocessor, X3000 syntax).

Modules: `preprocess` (our C preprocessor: includes, macros, conditionals, the source map),
`syntax/` (`lexer`, `lalr` the LALR driver over the prebuilt `fx_tables`, `builder` the AST
callbacks and error recovery, `ast` generated from `ast.cfg`, `printer`, `dump`; `_lark` is the
development-only path that computes the tables with Lark).  Imports nothing from the layers after
it (sema, effect, ir, back, runtime, app: tests/test_layers.py).
"""
