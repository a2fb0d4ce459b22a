# Camera for the camera rostest: a video file the test writes.
cameras:
  camera_test:
    device: /tmp/coder_rostest_camera.avi  # camera.test sets ~device under $CODER_TEST_TMP
    crop: [0, 0, 160, 240]
    rate: 50
    reconnect_period: 0.1
