"""The helicopter: the rigid-body equations of eqs. (3.10)-(3.13), the X-Cell model, trim, linear models, the hover case, the stability derivatives and the chapters' studies of them."""
