"""Policy files: the backend-neutral document every trained agent is exported to and that the Rust runtime and the
agent FMUs read (`policy`: layout, numpy evaluation, atomic save), and its ONNX form (`onnx_export`, outside the
core: it needs the onnx extra). Each training backend turns its own model into this document; this package knows
none of them."""
