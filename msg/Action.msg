# One agent action. Every value is normalised to [-1, 1]; values outside that
# range, NaN or inf are refused by every node that receives them.
float32 dx       # end-effector displacement along the base x axis, in steps (x step size [m])
float32 dy       # end-effector displacement along the base y axis, in steps (x step size [m])
float32 dz       # end-effector displacement along the base z axis (up), in steps (x step size [m])
float32 gripper  # gripper command: -1 close fully .. +1 open fully
