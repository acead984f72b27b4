title: Tendon-driven mechanisms, recomputed
author: The repro project
copyright: "2026"
only_build_toc_files: true

execute:
  execute_notebooks: cache
  raise_on_error: true
  timeout: 600
  allow_errors: false

parse:
  myst_enable_extensions:
    - amsmath
    - dollarmath
    - colon_fence
    - deflist

bibtex_bibfiles:
  - references.bib

html:
  use_issues_button: false
  use_repository_button: false
  use_edit_page_button: false
  use_download_button: true
  use_multitoc_numbering: true

launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  colab_url: ""
  thebe: false

sphinx:
  local_extensions:
    dedupe_scripts: _ext
    book_equations: _ext
    book_outputs: _ext
  extra_extensions:
    - sphinx_proof
    - sphinx-mathjax-offline
    - sphinx.ext.autodoc
  config:
    # The API reference (api*.md): every public member, in source order, with
    # the bare names in signatures (the page headings carry the module).
    autodoc_default_options:
      members: true
      undoc-members: true
      member-order: bysource
      show-inheritance: true
    add_module_names: false
    # No intersphinx offline: the types of numpy, pandas, matplotlib, sympy and
    # of the standard library in signatures have nothing to link to.  Only
    # py:class targets outside repro are ignored; a reference to repro's own
    # code that does not resolve stays an error.
    nitpick_ignore_regex:
      - [py:class, "(numpy|np|pandas|matplotlib|sympy)(\\..+)?"]
      - [py:class, "(pathlib|argparse|collections\\.abc|typing)\\.[A-Za-z]+"]
    nb_execution_raise_on_error: true
    # The book's own equations are (B1), (B2), ... (book/_ext/book_equations.py),
    # so that they cannot be read as the papers' numbers.
    math_eqref_format: "(B{number})"
    # The book's figures and tables likewise: Figure B1, Table B1, ... on each page,
    # so that "Table 2" always means the paper's.  Code cells caption their outputs
    # through book/_ext/book_outputs.py.
    numfig_format:
      figure: "Figure B%s"
      table: "Table B%s"
      code-block: "Listing %s"
      section: "Section %s"
    bibtex_reference_style: author_year
    html_show_copyright: false
    suppress_warnings: ["mystnb.unknown_mime_type"]
