# Contents of the replay buffer.
uint64 demo_transitions     # stored demonstration transitions (never evicted)
uint64 online_transitions   # stored online transitions
uint64 demo_episodes        # complete demonstration episodes
uint64 online_episodes      # online episodes with at least one stored transition
uint64 capacity             # [transitions] before online data is evicted
uint64 disk_bytes           # [bytes] used by the log segments on disk
uint64 inserted_total       # transitions acknowledged since the buffer was created
uint32 max_episode_id       # largest episode id stored (new episodes take ids above it)
