control:
  foot_moment: Free
