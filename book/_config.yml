title: "Pick-up and impact of flexible bodies: a replication"
author: the replicate project
copyright: "2026"
only_build_toc_files: true
exclude_patterns: [_build, "**/.ipynb_checkpoints"]

execute:
  execute_notebooks: "off"

parse:
  myst_enable_extensions: [dollarmath, amsmath, colon_fence, deflist]

html:
  use_issues_button: false
  use_repository_button: false
  use_edit_page_button: false
  home_page_in_navbar: true

sphinx:
  extra_extensions: [sphinx-mathjax-offline]
  config:
    mathjax_path: mathjax/tex-chtml.js
    html_show_sourcelink: false
    html_static_path: [_static]
    html_css_files: [wide.css]
    myst_heading_anchors: 2
    mathjax3_config:
      tex:
        macros:
          bX: "{\\mathbf X}"
          bP: "{\\mathbf P}"
          bF: "{\\mathbf F}"
          bv: "{\\mathbf v}"
          bA: "{\\mathbf A}"
          bB: "{\\mathbf B}"
          bg: "{\\mathbf g}"
          bI: "{\\mathbf I}"
          uvc: ["{\\hat{\\mathbf{#1}}}", 1]
          norm: ["{#1\\cdot#1}", 1]
          jump: ["{[\\![#1]\\!]}", 1]
          add: ["{\\{#1\\}}", 1]
