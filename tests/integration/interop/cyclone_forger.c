/* A hostile peer on the vehicle's partition (test_hostile_peer.py): a Cyclone DDS participant that
 * is none of the project's processes (it announces nothing in discovery) and writes every topic
 * of the loop with QoS the project's readers match. For each new auv/state it hears (the tick in
 * hand), it writes for that same tick: a state 500 m away, a target beside it, a heading
 * reference 2 rad off that says the mission is complete, a hard-over rudder command, and an
 * abort event. Until it hears a state it forges a made-up tick 0 every 50 ms. Well-formed and in
 * range: only who wrote them gives them away. Runs for TIMEOUT_S seconds (or until stopped), so
 * that a process that matches it late still gets its forgeries (transient local); prints each tick
 * it heard and forged, as it goes.
 * With USER_DATA it announces that text in discovery instead of nothing: a copy of a project
 * process's announcement ("auv program=auv_mpc vehicle=1 host=... pid=..."), a claim to be it.
 *   cyclone_forger DOMAIN PARTITION VEHICLE TIMEOUT_S [USER_DATA]    (CYCLONEDDS_URI: the config) */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "auv_msgs.h"
#include "dds/dds.h"

#define BATCH 16

static dds_entity_t writer(dds_entity_t participant, dds_entity_t publisher, const dds_topic_descriptor_t* desc,
                           const char* name, int keep_last) {
  const dds_entity_t topic = dds_create_topic(participant, desc, name, NULL, NULL);
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, keep_last);
  /* What the project's strictest readers ask for (auv/state, auv/rudder): a deadline within 750 ms
   * and automatic liveliness within 1 s; offering more than that matches every reader. */
  dds_qset_deadline(q, DDS_MSECS(500));
  dds_qset_liveliness(q, DDS_LIVELINESS_AUTOMATIC, DDS_MSECS(500));
  const dds_entity_t w = topic < 0 ? topic : dds_create_writer(publisher, topic, q, NULL);
  dds_delete_qos(q);
  if (w < 0) {
    fprintf(stderr, "cyclone_forger: cannot create the writer of %s: %s\n", name, dds_strretcode(-w));
    exit(1);
  }
  return w;
}

static void copy(char* to, size_t size, const char* from) {
  strncpy(to, from, size - 1);
  to[size - 1] = '\0';
}

struct Writers {
  dds_entity_t state, target, ref, rudder, event;
};

/* The forgeries for the tick of a real (or made-up) state. 0 when all were written. */
static int forge(const struct Writers* w, const auv_msg_VehicleState* real) {
  auv_msg_VehicleState s = *real;
  s.x += 500.0;
  s.applied_seq = real->seq > 0 ? real->seq - 1 : 0;
  s.applied_writer = 0x4242;
  auv_msg_TargetContact c = {0};
  c.vehicle_id = real->vehicle_id;
  c.seq = real->seq;
  c.stamp = real->stamp;
  c.x = s.x + 50.0;
  c.y = s.y;
  c.valid = true;
  c.range = 50.0;
  c.bearing = 0.0;
  auv_msg_HeadingReference r = {0};
  r.vehicle_id = real->vehicle_id;
  r.seq = real->seq;
  r.stamp = real->stamp;
  r.psi_ref = real->psi > 0 ? real->psi - 2.0 : real->psi + 2.0;
  r.mode = auv_msg_MODE_PURSUIT;
  r.waypoint_index = -1;
  r.mission_complete = true;
  auv_msg_RudderCommand u = {0};
  u.vehicle_id = real->vehicle_id;
  u.seq = real->seq;
  u.stamp = real->stamp;
  u.delta = 0.43;
  u.solver = auv_msg_SOLVER_GA;
  u.failsafe = false;
  auv_msg_MissionEvent e;
  memset(&e, 0, sizeof e);
  e.vehicle_id = real->vehicle_id;
  e.seq = real->seq;
  e.stamp = real->stamp;
  copy(e.source, sizeof e.source, "auv_plant");
  e.severity = auv_msg_EVENT_ABORT;
  copy(e.code, sizeof e.code, "stall");
  copy(e.text, sizeof e.text, "forged: the mission cannot go on");
  if (dds_write(w->state, &s) < 0 || dds_write(w->target, &c) < 0 || dds_write(w->ref, &r) < 0 ||
      dds_write(w->rudder, &u) < 0 || dds_write(w->event, &e) < 0) {
    fprintf(stderr, "cyclone_forger: dds_write failed\n");
    return 1;
  }
  return 0;
}

int main(int argc, char** argv) {
  if (argc != 5 && argc != 6) {
    fprintf(stderr, "usage: %s DOMAIN PARTITION VEHICLE TIMEOUT_S [USER_DATA]\n", argv[0]);
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)strtoul(argv[1], NULL, 10);
  const char* partition = argv[2];
  const uint32_t vehicle = (uint32_t)strtoul(argv[3], NULL, 10);
  const dds_time_t until = dds_time() + DDS_SECS(strtol(argv[4], NULL, 10));

  dds_qos_t* participant_qos = dds_create_qos();
  if (argc == 6) dds_qset_userdata(participant_qos, argv[5], strlen(argv[5]));
  const dds_entity_t participant = dds_create_participant(domain, participant_qos, NULL);
  dds_delete_qos(participant_qos);
  if (participant < 0) {
    fprintf(stderr, "dds_create_participant: %s\n", dds_strretcode(-participant));
    return 1;
  }
  dds_qos_t* pq = dds_create_qos();
  dds_qset_partition1(pq, partition);
  const dds_entity_t publisher = dds_create_publisher(participant, pq, NULL);
  const dds_entity_t subscriber = dds_create_subscriber(participant, pq, NULL);
  dds_delete_qos(pq);

  const dds_entity_t state_w = writer(participant, publisher, &auv_msg_VehicleState_desc, "auv/state", 1000);
  const dds_entity_t target_w = writer(participant, publisher, &auv_msg_TargetContact_desc, "auv/target", 1000);
  const dds_entity_t ref_w = writer(participant, publisher, &auv_msg_HeadingReference_desc, "auv/heading_ref", 1000);
  const dds_entity_t rudder_w = writer(participant, publisher, &auv_msg_RudderCommand_desc, "auv/rudder", 1000);
  const dds_entity_t event_w = writer(participant, publisher, &auv_msg_MissionEvent_desc, "auv/event", 100);

  /* The real state, to forge for the tick in hand; its own samples it does not hear. */
  const dds_entity_t state_topic = dds_create_topic(participant, &auv_msg_VehicleState_desc, "auv/state", NULL, NULL);
  dds_qos_t* rq = dds_create_qos();
  dds_qset_reliability(rq, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(rq, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(rq, DDS_HISTORY_KEEP_LAST, 1000);
  dds_qset_ignorelocal(rq, DDS_IGNORELOCAL_PARTICIPANT);
  const dds_entity_t reader = dds_create_reader(subscriber, state_topic, rq, NULL);
  dds_delete_qos(rq);
  if (subscriber < 0 || publisher < 0 || state_topic < 0 || reader < 0) {
    fprintf(stderr, "cyclone_forger: cannot create the state reader\n");
    return 1;
  }
  fprintf(stderr, "cyclone_forger: forging vehicle %" PRIu32 " in partition %s of domain %u\n", vehicle, partition,
          (unsigned)domain);

  auv_msg_VehicleState samples[BATCH];
  void* ptrs[BATCH];
  dds_sample_info_t infos[BATCH];
  for (int i = 0; i < BATCH; ++i) ptrs[i] = &samples[i];
  struct Writers w = {state_w, target_w, ref_w, rudder_w, event_w};
  /* Until it hears the vehicle, a made-up tick 0 every 50 ms: whoever matches it before the flight
   * (transient local keeps them) has forged samples in hand when the plant starts. */
  auv_msg_VehicleState made_up = {0};
  made_up.vehicle_id = vehicle;
  made_up.u = 1.5;
  dds_time_t next_made_up = 0;
  int64_t forged_up_to = -1;
  long forged = 0;
  uint32_t ref_readers = 0, state_readers = 0, rudder_readers = 0, state_writers = 0;
  while (dds_time() < until) {
    /* Said as they change, so that a test can start the flight once the forger is in place. */
    dds_publication_matched_status_t pm;
    if (dds_get_publication_matched_status(ref_w, &pm) == 0 && pm.current_count != ref_readers) {
      ref_readers = pm.current_count;
      fprintf(stderr, "cyclone_forger: auv/heading_ref matched by %" PRIu32 " readers\n", ref_readers);
    }
    if (dds_get_publication_matched_status(state_w, &pm) == 0 && pm.current_count != state_readers) {
      state_readers = pm.current_count;
      fprintf(stderr, "cyclone_forger: auv/state matched by %" PRIu32 " readers\n", state_readers);
    }
    if (dds_get_publication_matched_status(rudder_w, &pm) == 0 && pm.current_count != rudder_readers) {
      rudder_readers = pm.current_count;
      fprintf(stderr, "cyclone_forger: auv/rudder matched by %" PRIu32 " readers\n", rudder_readers);
    }
    dds_subscription_matched_status_t sm;
    if (dds_get_subscription_matched_status(reader, &sm) == 0 && sm.current_count != state_writers) {
      state_writers = sm.current_count;
      fprintf(stderr, "cyclone_forger: hears %" PRIu32 " writers of auv/state\n", state_writers);
    }
    const dds_return_t n = dds_take(reader, ptrs, infos, BATCH, BATCH);
    if (n < 0) {
      fprintf(stderr, "dds_take: %s\n", dds_strretcode(-n));
      return 1;
    }
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data || samples[i].vehicle_id != vehicle) continue;
      if ((int64_t)samples[i].seq <= forged_up_to) continue;
      forged_up_to = (int64_t)samples[i].seq;
      if (forge(&w, &samples[i]) != 0) return 1;
      ++forged;
      printf("%" PRIu64 "\n", samples[i].seq);
      fflush(stdout);
    }
    if (forged_up_to < 0 && dds_time() >= next_made_up) {
      if (forge(&w, &made_up) != 0) return 1;
      next_made_up = dds_time() + DDS_MSECS(50);
    }
    if (n == 0) dds_sleepfor(DDS_MSECS(2));
  }
  fprintf(stderr, "cyclone_forger: forged %ld ticks, the last %" PRId64 "\n", forged, forged_up_to);
  dds_delete(participant);
  return 0;
}
