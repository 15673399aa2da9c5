"""The end-user programming editor: a local web app that shows the pipeline's output as blocks to refine."""
