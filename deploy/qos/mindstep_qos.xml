<?xml version="1.0" encoding="UTF-8"?>
<!-- QoS of every mindstep topic (DESIGN.md, "Topics"). Components load this file explicitly and
     create each writer and reader from its profile by name: no QoS is set in code.
     Profile names: <topic>.writer and <topic>.reader (robot state and torques have a real-time and
     a lockstep variant). Readers request what writers offer, so each pair is compatible. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <!-- Every component: discovery lease 5 s so a vanished participant is dropped promptly. -->
    <participant profile_name="mindstep.participant">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>5</sec><nanosec>0</nanosec></leaseDuration>
            <leaseAnnouncement><sec>1</sec><nanosec>0</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- eeg_info: Stream description, published once per stream (and again on change). Late joiners (a decoder or viewer started after the source) must get it: reliable, transient-local, keep the last one per stream. -->
    <data_writer profile_name="eeg_info.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
    </data_writer>
    <data_reader profile_name="eeg_info.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- eeg_chunk: 2048 Hz in 1/128-s chunks (128 chunks/s). A lost chunk is a hole in the filters' and covariance's input, so reliable; history bounded to 32 chunks (0.25 s) so a slow reader cannot make the source buffer without limit. Deadline 50 ms (~6 chunk periods) and a 0.5-s liveliness lease let the decoder notice a stalled or killed source quickly and force c_t = 0. Volatile: old EEG is useless to a late joiner. -->
    <data_writer profile_name="eeg_chunk.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>32</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>10000000</nanosec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>50000000</nanosec></period></deadline>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>100000000</nanosec></announcement_period></liveliness>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <!-- Heartbeats every 5 ms so acknowledgments (and flow control on them) come promptly;
           the 3-s default would stall a writer that waits for its readers. -->
      <times><heartbeatPeriod><sec>0</sec><nanosec>5000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="eeg_chunk.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>32</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>50000000</nanosec></period></deadline>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>500000000</nanosec></lease_duration></liveliness>
      </qos>
    </data_reader>

    <!-- marker: Cues, trial labels, annotations: rare events that training depends on; none may be lost, so reliable keep-all. Transient-local so a recorder that joins late still gets the cues already sent. -->
    <data_writer profile_name="marker.writer">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <!-- Heartbeats every 5 ms so acknowledgments (and flow control on them) come promptly;
           the 3-s default would stall a writer that waits for its readers. -->
      <times><heartbeatPeriod><sec>0</sec><nanosec>5000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="marker.reader">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- decoder_output: c_t at 128 Hz to the controller. A lost command changes the way-point by one delta_h, so reliable with a short history (keep the 8 newest). Deadline 16 ms (~2 periods) and a 0.25-s liveliness lease: a controller must notice a dead decoder and stop applying its commands. -->
    <data_writer profile_name="decoder_output.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>5000000</nanosec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>16000000</nanosec></period></deadline>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>50000000</nanosec></announcement_period></liveliness>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <!-- Heartbeats every 5 ms so acknowledgments (and flow control on them) come promptly;
           the 3-s default would stall a writer that waits for its readers. -->
      <times><heartbeatPeriod><sec>0</sec><nanosec>5000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="decoder_output.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>16000000</nanosec></period></deadline>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration></liveliness>
      </qos>
    </data_reader>

    <!-- decoder_output.stream: the stream-clock (lockstep, batch) variant. The decoder decodes the chunks queued while it trained as fast as it can, thousands of outputs in a burst; with the 8-deep history a busy reader (a controller waiting on c_t, a recorder) lost some. Keep the newest 8192 (64 s of outputs) on both sides: a reader that falls that far behind on a burst is broken, anything less arrives whole. (Keep-all with a 512-sample limit stopped the stream for good after 512 outputs in decoder_stream_clock_test.) The deadline and lease are those of the other variant, so its readers (monitors) still match. -->
    <data_writer profile_name="decoder_output.stream.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8192</depth></historyQos>
        <!-- Fast DDS's defaults (5000 samples, 400 per instance) would cap the history. -->
        <resourceLimitsQos><max_samples>8192</max_samples><max_instances>1</max_instances><max_samples_per_instance>8192</max_samples_per_instance><allocated_samples>256</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>16000000</nanosec></period></deadline>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>50000000</nanosec></announcement_period></liveliness>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>5000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <!-- No deadline requested: on the stream clock no wall-clock rate is promised. -->
    <data_reader profile_name="decoder_output.stream.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8192</depth></historyQos>
        <!-- Fast DDS's defaults (5000 samples, 400 per instance) would cap the history. -->
        <resourceLimitsQos><max_samples>8192</max_samples><max_instances>1</max_instances><max_samples_per_instance>8192</max_samples_per_instance><allocated_samples>256</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration></liveliness>
      </qos>
    </data_reader>

    <!-- plan_request: Requests to the planner: rare, must arrive; transient-local so a planner started after the request still serves it. -->
    <data_writer profile_name="plan_request.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
    </data_writer>
    <data_reader profile_name="plan_request.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- contact_plan: The planned contact sequence, produced on request; a controller started later must still get it: reliable, transient-local, last plan per id. -->
    <data_writer profile_name="contact_plan.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>500000000</nanosec></max_blocking_time></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
    </data_writer>
    <data_reader profile_name="contact_plan.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <!-- robot_state.realtime: Real-time mode: 1 kHz state. A late state is worthless because a newer one is 1 ms away, so best-effort, keep-last 1 (no retransmission delays). Deadline 2 ms offered / 5 ms requested: the controller counts missed states. -->
    <data_writer profile_name="robot_state.realtime.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>2000000</nanosec></period></deadline>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
    </data_writer>
    <data_reader profile_name="robot_state.realtime.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <deadline><period><sec>0</sec><nanosec>5000000</nanosec></period></deadline>
      </qos>
    </data_reader>

    <!-- robot_state.lockstep: Lockstep (batch) mode: each plant step waits for the torque answering its state, so no state may be lost: reliable, small history. No deadline: simulated time runs as fast as the machine allows. -->
    <data_writer profile_name="robot_state.lockstep.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <!-- Heartbeats every 5 ms so acknowledgments (and flow control on them) come promptly;
           the 3-s default would stall a writer that waits for its readers. -->
      <times><heartbeatPeriod><sec>0</sec><nanosec>5000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="robot_state.lockstep.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <!-- joint_torques.realtime: Real-time mode: torques at the control rate; the plant holds the last torque (zero-order hold), so a lost sample costs one period of stale torque, while a retransmitted one would arrive too late: best-effort, keep-last 1. -->
    <data_writer profile_name="joint_torques.realtime.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
    </data_writer>
    <data_reader profile_name="joint_torques.realtime.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <!-- joint_torques.lockstep: Lockstep mode: the plant's step k waits for the torque answering state k; reliable so it cannot be lost. -->
    <data_writer profile_name="joint_torques.lockstep.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <!-- Heartbeats every 5 ms so acknowledgments (and flow control on them) come promptly;
           the 3-s default would stall a writer that waits for its readers. -->
      <times><heartbeatPeriod><sec>0</sec><nanosec>5000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="joint_torques.lockstep.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <!-- controller_status: FSM state, way-point, task errors at ~100 Hz for viewers and recorders; only the newest matters: best-effort, keep-last 1. -->
    <data_writer profile_name="controller_status.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
    </data_writer>
    <data_reader profile_name="controller_status.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <!-- controller_status.lockstep: Lockstep (batch) mode: the simulated BMI user in the EEG source watches the robot through this stream and takes its clock from it, so every sample must arrive, in order: reliable. 256 samples (2.5 s at the 100-Hz status rate) bound what a slow reader can hold back; the source reads each one as it comes. Best-effort readers (monitors) still match this writer. -->
    <data_writer profile_name="controller_status.lockstep.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <!-- Heartbeats every 5 ms so a lost sample is repaired within a few controller ticks. -->
      <times><heartbeatPeriod><sec>0</sec><nanosec>5000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="controller_status.lockstep.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>256</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <!-- heartbeat: Health at ~2 Hz to the launcher: few samples, each tells whether a component is alive, so reliable; keep the last per component instance. Liveliness lease 2 s: a killed component is noticed even without its last heartbeat. -->
    <data_writer profile_name="heartbeat.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>2</sec><nanosec>0</nanosec></lease_duration><announcement_period><sec>0</sec><nanosec>400000000</nanosec></announcement_period></liveliness>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
    </data_writer>
    <data_reader profile_name="heartbeat.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>2</sec><nanosec>0</nanosec></lease_duration></liveliness>
      </qos>
    </data_reader>

    <!-- operator_command: Start, pause, next step, stop: rare and must not be lost; transient-local so a component that (re)starts late still sees the last command per target. -->
    <data_writer profile_name="operator_command.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
    </data_writer>
    <data_reader profile_name="operator_command.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>
  </profiles>
</dds>
