title: Tendon-driven mechanisms, recomputed
author: The repro project
copyright: "2026"
only_build_toc_files: true

execute:
  execute_notebooks: force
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
  extra_extensions:
    - sphinx_proof
    - sphinx-mathjax-offline
  config:
    nb_execution_raise_on_error: true
    bibtex_reference_style: author_year
    html_show_copyright: false
    suppress_warnings: ["mystnb.unknown_mime_type"]
