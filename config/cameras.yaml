# Real cameras (coder::camera::CameraConfig), one camera node per entry:
#   rosrun coder camera _camera:=camera_shoulder
# The paper crops each stream to the work area, then downsamples to 100x100.
# crop: [x, y, width, height] in pixels of the captured frame; width 0 keeps
# the centred largest square. device: /dev/videoN, an index, a file or a URL.
cameras:
  camera_shoulder:            # RealSense D415 RGB over the shoulder (1280x720)
    device: /dev/video4
    capture_width: 1280
    capture_height: 720
    crop: [280, 0, 720, 720]
    rate: 30                  # [Hz]
    image_size: 100           # [px] must match observation.image_size in coder.yaml
    fovy: 42                  # [deg] of the cropped image, for camera_info
  camera_gripper:             # USB camera inside the gripper (640x480)
    device: /dev/video0
    capture_width: 640
    capture_height: 480
    crop: [0, 0, 0, 0]        # centred 480x480 square
    rate: 30
    image_size: 100
    fovy: 75
