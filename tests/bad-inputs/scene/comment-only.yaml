# a scene file with nothing but comments

# frames: 20
