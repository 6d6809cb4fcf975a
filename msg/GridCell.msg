# A grid cell: x the column from the left, y the row from the bottom (ROS map frame).
# Cell [x, y] is centred at ((x + 0.5) c, (y + 0.5) c) metres in the map frame (c = cell_size).
int32 x
int32 y
