format: jb-book
root: intro
parts:
  - caption: Takuma 2020, the monopod
    chapters:
      - file: monopod_model
      - file: geometric_design
      - file: experiments
      - file: simulation
      - file: engines
      - file: contradictions
  - caption: Ozawa, Kobayashi & Hashirii 2014, tendon-driven mechanisms
    chapters:
      - file: tdm_classification
      - file: tdm_design
      - file: tdm_atlas
      - file: fingers
  - caption: Between the papers
    chapters:
      - file: bridge
  - caption: Using the book
    chapters:
      - file: install
      - file: own_robot
      - file: notation
      - file: glossary
      - file: reexecute
      - file: benchmarks
      - file: api
        sections:
          - file: api_common
          - file: api_takuma
          - file: api_ozawa
      - file: references
