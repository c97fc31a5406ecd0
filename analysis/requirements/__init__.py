"""Requirements as data: certification and handling-qualities criteria, read and evaluated on the modes."""
