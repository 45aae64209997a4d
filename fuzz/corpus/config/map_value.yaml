body:
  height: {m: 1.8}
