# Bad input: misspelt key (tests/problem_test.cc checks file, line, column, key).
robot: anymal
duraton: 3.0
