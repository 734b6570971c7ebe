# Property-based tests (issue 7).
