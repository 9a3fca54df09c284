# Example programs (added with the walk, dribble and kick issues).
