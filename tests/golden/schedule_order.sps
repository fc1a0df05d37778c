param g = schedule linear { 0 s: 0 /s, 5 s: 20 /s, 3 s: 1 /s }
