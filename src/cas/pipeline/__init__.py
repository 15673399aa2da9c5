"""The paper's three steps (entity inference, command translation, post-processing), composed."""
