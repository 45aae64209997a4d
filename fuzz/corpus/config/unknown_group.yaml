giat:
  steps: 8
zzz:
  q: 1
