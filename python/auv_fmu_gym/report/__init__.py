"""The demo's report: the committed controllers flown on a sample of the sealed suites' test splits and on the
scenes worth seeing, as one compact table on the terminal and one self-contained HTML page (figures embedded, no
network needed to open it).

Layers inside: `flights` flies (the Rust policy runtime for the suites and trajectories, FMPy for the sonar) and
returns plain data, `tables` turns evaluation documents into the summary (the runtime's own statistics, pooled),
`figures` draws with matplotlib, `page` writes the HTML, and `build` strings them together (`auv-fmu-gym report`)."""
