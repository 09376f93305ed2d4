#include "clustering.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "boundary_smoothness.h"
#include "cluster_stats.h"
#include "merge_cost.h"
#include "primitive_fitter.h"

namespace primseg {
namespace {

constexpr uint32_t kNone = 0xFFFFFFFFu;

/// Speed (issue #5), a deliberate departure from re-evaluating every pair of a grown cluster:
/// when the surviving cluster of a merge has more neighbours than this, only its pairs whose
/// shared boundary changed are re-evaluated at once; the others keep their queued entries,
/// which are re-evaluated lazily when they reach the top of the queue (see run()). Without it
/// a large cluster growing one face at a time along a long front (a finely tessellated
/// cylinder) re-evaluates its whole front per merge, which makes the clustering quadratic.
/// Below the threshold the clustering is exactly the eager one.
constexpr size_t kEagerUpdateDegree = 32;

/// Two adjacent clusters and the mesh edges between them.
struct ClusterPair {
  uint32_t a = kNone;
  uint32_t b = kNone;
  uint32_t version = 0;
  bool alive = true;
  double sharedLength = 0.0;  // relative to the bbox diagonal
  // The shared mesh edges, a linked list in sharedEdgeNodes_ (first to last, in the order they
  // were added): joining two lists on a merge is O(1) and allocates nothing.
  uint32_t firstSharedEdge = kNone;
  uint32_t lastSharedEdge = kNone;
  // What the evaluation behind the queued entry of this `version` chose. Nothing that
  // evaluation read changes while the version stands (any merge of a or b re-pushes the pair),
  // so the merge reuses it instead of evaluating the pair a second time.
  double unionErrorSum = 0.0;
  PrimitiveType unionType = PrimitiveType::kPlane;
  uint32_t evaluatedAt = 0;  // merges done when the pair was last evaluated
  uint32_t other(uint32_t c) const { return c == a ? b : a; }
};

struct SharedEdgeNode {
  uint32_t edge = 0;
  uint32_t next = kNone;
};

struct MergeEvaluation {
  bool valid = false;
  double cost = 0.0;
  double smoothness = 0.0;
  PrimitiveChoice choice;
};

/// A queued merge; stale entries (version changed) are skipped when popped.
struct QueueEntry {
  double cost;
  double smoothness;
  uint32_t unionFaces;
  uint32_t low;
  uint32_t high;
  uint32_t pair;
  uint32_t version;
};

// Deterministic order: cost, then smoothness (ties on exact CAD data), then the smaller union
// (balanced growth), then cluster ids. Never floating-point noise alone.
struct LaterInQueue {
  bool operator()(const QueueEntry& x, const QueueEntry& y) const {
    if (x.cost != y.cost) return x.cost > y.cost;
    if (x.smoothness != y.smoothness) return x.smoothness > y.smoothness;
    if (x.unionFaces != y.unionFaces) return x.unionFaces > y.unionFaces;
    if (x.low != y.low) return x.low > y.low;
    return x.high > y.high;
  }
};

class HierarchicalClustering {
 public:
  HierarchicalClustering(const Mesh& mesh, const ClusteringOptions& options)
      : mesh_(mesh), options_(options), frame_(NormalizedFrame::ofMesh(mesh)), turning_(mesh) {}

  Expected<MergeTree> run(const ProgressCallback& progress);

 private:
  void initialise();
  MergeEvaluation evaluate(const ClusterPair& pair) const;
  double smoothnessChange(const ClusterPair& pair) const;
  void push(uint32_t pairIndex);
  void enqueue(uint32_t pairIndex, const MergeEvaluation& evaluation);
  QueueEntry entryOf(uint32_t pairIndex, const MergeEvaluation& evaluation) const;
  bool isStale(const ClusterPair& pair) const {
    return pair.evaluatedAt < std::max(lastChange_[pair.a], lastChange_[pair.b]);
  }
  void merge(uint32_t pairIndex, const MergeEvaluation& evaluation, MergeTree& tree);
  void detachPair(uint32_t cluster, uint32_t pairIndex);
  void compactQueue();
  ClusterSummary summary(uint32_t c) const {
    return {clusterType_[c], clusterError_[c], stats_[c].area()};
  }

  const Mesh& mesh_;
  ClusteringOptions options_;
  NormalizedFrame frame_;
  BoundaryTurning turning_;

  std::vector<ClusterStats> stats_;  // by cluster id (= id of its founding face)
  std::vector<PrimitiveType> clusterType_;
  std::vector<double> clusterError_;
  std::vector<double> clusterBoundary_;  // boundary length / diagonal
  std::vector<uint32_t> clusterNode_;    // merge tree node of the cluster
  std::vector<uint32_t> clusterOfFace_;
  std::vector<uint32_t> firstFace_, lastFace_, nextFace_;  // face lists per cluster
  std::vector<double> edgeLength_;                         // relative to the diagonal

  std::vector<ClusterPair> pairs_;
  std::vector<SharedEdgeNode> sharedEdgeNodes_;
  std::vector<std::vector<uint32_t>> pairsOfCluster_;
  std::vector<uint32_t> scratchPairOf_;  // cluster -> pair with the surviving cluster
  std::vector<uint32_t> lastChange_;     // cluster -> merges done when it last grew
  std::vector<uint32_t> touchedPairs_;
  mutable std::vector<uint32_t> vertexVisit_;  // smoothnessChange scratch: stamp per vertex
  mutable uint32_t visitStamp_ = 0;  // scratch: pairs whose shared boundary a merge changed
  uint32_t mergeCount_ = 0;
  // A binary heap (std::push_heap/pop_heap with LaterInQueue, as std::priority_queue) that
  // compactQueue() can sweep: superseded entries would otherwise pile up to several per face.
  std::vector<QueueEntry> queue_;
  size_t alivePairs_ = 0;
};

void HierarchicalClustering::initialise() {
  const uint32_t faceCount = static_cast<uint32_t>(mesh_.faceCount());
  stats_.resize(faceCount);
  clusterType_.assign(faceCount, PrimitiveType::kPlane);
  clusterError_.assign(faceCount, 0.0);
  clusterBoundary_.assign(faceCount, 0.0);
  clusterNode_.resize(faceCount);
  clusterOfFace_.resize(faceCount);
  firstFace_.resize(faceCount);
  lastFace_.resize(faceCount);
  nextFace_.assign(faceCount, kNone);
  pairsOfCluster_.assign(faceCount, {});
  scratchPairOf_.assign(faceCount, kNone);
  lastChange_.assign(faceCount, 0);
  vertexVisit_.assign(mesh_.vertexCount(), 0);

  edgeLength_.resize(mesh_.edgeVertices.size());
  for (size_t e = 0; e < mesh_.edgeVertices.size(); ++e) {
    const auto& ev = mesh_.edgeVertices[e];
    edgeLength_[e] = (mesh_.vertices[ev[0]] - mesh_.vertices[ev[1]]).norm() / frame_.diagonal;
  }
  for (uint32_t f = 0; f < faceCount; ++f) {
    stats_[f] = ClusterStats::ofFace(mesh_, f, frame_);
    clusterNode_[f] = f;
    clusterOfFace_[f] = f;
    firstFace_[f] = lastFace_[f] = f;
    for (uint32_t e : mesh_.faceEdges[f]) clusterBoundary_[f] += edgeLength_[e];
  }

  // One pair per two faces sharing an edge (all pairs around a non-manifold edge). The pair of
  // two faces is found among the few pairs of the first one (no hash map: its memory would
  // set the peak of a large mesh).
  sharedEdgeNodes_.reserve(mesh_.edgeVertices.size());
  for (uint32_t e = 0; e < mesh_.edgeVertices.size(); ++e) {
    const uint32_t begin = mesh_.edgeFaceOffsets[e], end = mesh_.edgeFaceOffsets[e + 1];
    for (uint32_t i = begin; i < end; ++i)
      for (uint32_t j = i + 1; j < end; ++j) {
        uint32_t f = mesh_.edgeFaceList[i], g = mesh_.edgeFaceList[j];
        if (f == g) continue;
        if (f > g) std::swap(f, g);
        uint32_t pairIndex = kNone;
        for (uint32_t p : pairsOfCluster_[f])
          if (pairs_[p].b == g) pairIndex = p;
        if (pairIndex == kNone) {
          pairIndex = static_cast<uint32_t>(pairs_.size());
          ClusterPair pair;
          pair.a = f;
          pair.b = g;
          pairs_.push_back(pair);
          pairsOfCluster_[f].push_back(pairIndex);
          pairsOfCluster_[g].push_back(pairIndex);
        }
        ClusterPair& pair = pairs_[pairIndex];
        const uint32_t node = static_cast<uint32_t>(sharedEdgeNodes_.size());
        sharedEdgeNodes_.push_back({e, kNone});
        if (pair.lastSharedEdge == kNone)
          pair.firstSharedEdge = node;
        else
          sharedEdgeNodes_[pair.lastSharedEdge].next = node;
        pair.lastSharedEdge = node;
        pair.sharedLength += edgeLength_[e];
      }
  }
  for (uint32_t p = 0; p < pairs_.size(); ++p) push(p);
}

double HierarchicalClustering::smoothnessChange(const ClusterPair& pair) const {
  // eq. 7: Σθ(i∪j) - Σθ(i) - Σθ(j) over the vertices of the shared boundary (elsewhere the
  // boundaries are unchanged), plus Rate(B/D) of the union.
  const uint32_t a = pair.a, b = pair.b;
  const auto clusterOf = [&](uint32_t f) { return clusterOfFace_[f]; };
  double change = 0.0;
  // Each vertex of the shared boundary once (a stamp per vertex: exact for any length).
  uint32_t stamp = ++visitStamp_;
  if (stamp == 0) {  // wrapped around
    std::fill(vertexVisit_.begin(), vertexVisit_.end(), 0u);
    stamp = visitStamp_ = 1;
  }
  for (uint32_t n = pair.firstSharedEdge; n != kNone; n = sharedEdgeNodes_[n].next) {
    for (uint32_t v : mesh_.edgeVertices[sharedEdgeNodes_[n].edge]) {
      if (vertexVisit_[v] == stamp) continue;
      vertexVisit_[v] = stamp;
      change += turning_.mergeTurningChangeAt(v, a, b, clusterOf);
    }
  }
  const double unionBoundary = clusterBoundary_[a] + clusterBoundary_[b] - 2.0 * pair.sharedLength;
  return change + std::max(0.0, unionBoundary);
}

MergeEvaluation HierarchicalClustering::evaluate(const ClusterPair& pair) const {
  MergeEvaluation result;
  const ClusterStats unionStats = ClusterStats::merged(stats_[pair.a], stats_[pair.b]);
  const ClusterSummary a = summary(pair.a), b = summary(pair.b);
  result.choice = choosePrimitive(unionStats, a, b, options_.allowedTypes);
  if (!result.choice.valid) return result;
  result.valid = true;
  const double weightedIncrease =
      result.choice.alpha * fitIncrease(result.choice.fit.errorSum, a, b);  // E_pri (eq. 2)
  result.smoothness = options_.boundarySmoothness ? smoothnessChange(pair) : 0.0;
  result.cost = options_.boundarySmoothness ? mergeCost(weightedIncrease, result.smoothness)
                                            : weightedIncrease;
  return result;
}

void HierarchicalClustering::push(uint32_t pairIndex) {
  ClusterPair& pair = pairs_[pairIndex];
  ++pair.version;
  const MergeEvaluation evaluation = evaluate(pair);
  if (!evaluation.valid) return;
  enqueue(pairIndex, evaluation);
}

void HierarchicalClustering::enqueue(uint32_t pairIndex, const MergeEvaluation& evaluation) {
  ClusterPair& pair = pairs_[pairIndex];
  pair.unionErrorSum = evaluation.choice.fit.errorSum;
  pair.unionType = evaluation.choice.fit.primitive.type;
  pair.evaluatedAt = mergeCount_;
  queue_.push_back(entryOf(pairIndex, evaluation));
  std::push_heap(queue_.begin(), queue_.end(), LaterInQueue());
}

void HierarchicalClustering::compactQueue() {
  // Drops entries of dead pairs and superseded versions. The live entries keep their order:
  // LaterInQueue is a strict total order on them (one live entry per pair, one pair per two
  // clusters), so the merges do not change.
  queue_.erase(std::remove_if(queue_.begin(), queue_.end(),
                              [&](const QueueEntry& entry) {
                                const ClusterPair& pair = pairs_[entry.pair];
                                return !pair.alive || pair.version != entry.version;
                              }),
               queue_.end());
  std::make_heap(queue_.begin(), queue_.end(), LaterInQueue());
}

QueueEntry HierarchicalClustering::entryOf(uint32_t pairIndex,
                                           const MergeEvaluation& evaluation) const {
  const ClusterPair& pair = pairs_[pairIndex];
  return {evaluation.cost,
          evaluation.smoothness,
          stats_[pair.a].faceCount + stats_[pair.b].faceCount,
          std::min(pair.a, pair.b),
          std::max(pair.a, pair.b),
          pairIndex,
          pair.version};
}

void HierarchicalClustering::detachPair(uint32_t cluster, uint32_t pairIndex) {
  auto& list = pairsOfCluster_[cluster];
  auto it = std::find(list.begin(), list.end(), pairIndex);
  if (it != list.end()) {
    *it = list.back();
    list.pop_back();
  }
}

void HierarchicalClustering::merge(uint32_t pairIndex, const MergeEvaluation& evaluation,
                                   MergeTree& tree) {
  ClusterPair& merged = pairs_[pairIndex];
  const uint32_t a = merged.a, b = merged.b;
  // The larger cluster survives, so relabelling costs O(F log F) over the whole run.
  const bool keepA = stats_[a].faceCount > stats_[b].faceCount ||
                     (stats_[a].faceCount == stats_[b].faceCount && a < b);
  const uint32_t keep = keepA ? a : b, gone = keepA ? b : a;

  MergeStep step;
  step.left = clusterNode_[a];
  step.right = clusterNode_[b];
  step.cost = static_cast<float>(evaluation.cost);
  step.type = evaluation.choice.fit.primitive.type;
  ClusterStats unionStats = ClusterStats::merged(stats_[a], stats_[b]);
  const double area = unionStats.area();
  step.relativeRms =
      area > 0.0
          ? static_cast<float>(std::sqrt(std::max(0.0, evaluation.choice.fit.errorSum) / area))
          : 0.0f;
  tree.steps.push_back(step);
  clusterNode_[keep] = tree.faceCount + static_cast<uint32_t>(tree.steps.size()) - 1;
  mergeCount_ = static_cast<uint32_t>(tree.steps.size());
  lastChange_[keep] = mergeCount_;

  clusterBoundary_[keep] =
      std::max(0.0, clusterBoundary_[a] + clusterBoundary_[b] - 2.0 * merged.sharedLength);
  stats_[keep] = std::move(unionStats);
  clusterType_[keep] = step.type;
  clusterError_[keep] = evaluation.choice.fit.errorSum;
  for (uint32_t f = firstFace_[gone]; f != kNone; f = nextFace_[f]) clusterOfFace_[f] = keep;
  nextFace_[lastFace_[keep]] = firstFace_[gone];
  lastFace_[keep] = lastFace_[gone];

  merged.alive = false;
  --alivePairs_;
  detachPair(keep, pairIndex);
  touchedPairs_.clear();
  for (uint32_t p : pairsOfCluster_[keep]) scratchPairOf_[pairs_[p].other(keep)] = p;
  for (uint32_t p : pairsOfCluster_[gone]) {
    if (p == pairIndex) continue;
    ClusterPair& moving = pairs_[p];
    const uint32_t neighbour = moving.other(gone);
    const uint32_t existing = scratchPairOf_[neighbour];
    if (existing != kNone) {
      ClusterPair& target = pairs_[existing];
      if (moving.firstSharedEdge != kNone) {
        if (target.lastSharedEdge == kNone)
          target.firstSharedEdge = moving.firstSharedEdge;
        else
          sharedEdgeNodes_[target.lastSharedEdge].next = moving.firstSharedEdge;
        target.lastSharedEdge = moving.lastSharedEdge;
      }
      target.sharedLength += moving.sharedLength;
      touchedPairs_.push_back(existing);
      moving.alive = false;
      --alivePairs_;
      moving.firstSharedEdge = moving.lastSharedEdge = kNone;
      detachPair(neighbour, p);
    } else {
      if (moving.a == gone)
        moving.a = keep;
      else
        moving.b = keep;
      pairsOfCluster_[keep].push_back(p);
      scratchPairOf_[neighbour] = p;
      touchedPairs_.push_back(p);
    }
  }
  pairsOfCluster_[gone] = {};
  stats_[gone] = ClusterStats{};
  for (uint32_t p : pairsOfCluster_[keep]) scratchPairOf_[pairs_[p].other(keep)] = kNone;
  if (pairsOfCluster_[keep].size() <= kEagerUpdateDegree) {
    for (uint32_t p : pairsOfCluster_[keep]) push(p);
  } else {
    for (uint32_t p : touchedPairs_) push(p);  // the rest is re-evaluated lazily (run())
  }
}

Expected<MergeTree> HierarchicalClustering::run(const ProgressCallback& progress) {
  MergeTree tree;
  tree.faceCount = static_cast<uint32_t>(mesh_.faceCount());
  tree.componentCount = mesh_.componentCount;
  if (progress && !progress(0.0)) return Error{ErrorCode::kCancelled, "segmentation cancelled"};
  initialise();
  const uint32_t expectedMerges =
      tree.faceCount > tree.componentCount ? tree.faceCount - tree.componentCount : 1;
  const uint32_t reportEvery = std::max<uint32_t>(1, expectedMerges / 100);
  tree.steps.reserve(expectedMerges);
  alivePairs_ = pairs_.size();
  while (!queue_.empty()) {
    if (queue_.size() > 2 * alivePairs_ + 1024) compactQueue();
    std::pop_heap(queue_.begin(), queue_.end(), LaterInQueue());
    const QueueEntry entry = queue_.back();
    queue_.pop_back();
    ClusterPair& pair = pairs_[entry.pair];
    if (!pair.alive || pair.version != entry.version) continue;
    if (isStale(pair)) {
      // Lazy re-evaluation (kEagerUpdateDegree): one of the clusters grew since the entry was
      // queued. Merge now if the fresh entry would still be first in the queue; otherwise
      // queue it at its new cost.
      ++pair.version;
      const MergeEvaluation fresh = evaluate(pair);
      if (!fresh.valid) continue;
      const QueueEntry freshEntry = entryOf(entry.pair, fresh);
      if (fresh.cost > entry.cost ||
          (!queue_.empty() && LaterInQueue()(freshEntry, queue_.front()))) {
        enqueue(entry.pair, fresh);
        continue;
      }
      merge(entry.pair, fresh, tree);
    } else {
      MergeEvaluation evaluation;  // as evaluated when queued (see ClusterPair::unionErrorSum)
      evaluation.valid = true;
      evaluation.cost = entry.cost;
      evaluation.smoothness = entry.smoothness;
      evaluation.choice.valid = true;
      evaluation.choice.fit.valid = true;
      evaluation.choice.fit.errorSum = pair.unionErrorSum;
      evaluation.choice.fit.primitive.type = pair.unionType;
      merge(entry.pair, evaluation, tree);
    }
    if (progress && tree.steps.size() % reportEvery == 0 &&
        !progress(std::min(1.0, static_cast<double>(tree.steps.size()) / expectedMerges)))
      return Error{ErrorCode::kCancelled, "segmentation cancelled"};
  }
  return tree;
}

}  // namespace

Expected<MergeTree> buildMergeTree(const Mesh& mesh, const ClusteringOptions& options,
                                   const ProgressCallback& progress) {
  HierarchicalClustering clustering(mesh, options);
  return clustering.run(progress);
}

}  // namespace primseg
