format: jb-book
root: intro
parts:
  - caption: Takuma 2020, the monopod
    chapters:
      - file: monopod_model
      - file: geometric_design
      - file: experiments
      - file: simulation
  - caption: Using the book
    chapters:
      - file: reexecute
      - file: references
