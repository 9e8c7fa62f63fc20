/**
 * `pipeline.classroom` (docs/api.md): start a class, its status, ask the
 * class an exercise and read the answers, from a script or a slide deck.
 */
import { answerId, type JudgedAnswer } from '../../core/practice/classAnswers';
import type { Answer } from '../../core/practice/check';
import type { Question } from './classQuestion';

/**
 * A student's answer as `pipeline.classroom.answers()` gives it: the latest, its verdict and mistake, the count of
 * answers sent, the first.
 */
export interface ClassAnswerEntry {
  /** Opaque, the same for every answer of one student to the question: what `show(id)` takes. */
  id: string;
  nickname: string;
  answer: Answer;
  correct: boolean;
  at: number;
  /** The mistake the answer matches (its id: src/core/practice/mistakeRules.ts), or null. */
  mistake: string | null;
  attempts: number;
  first: { answer: Answer; correct: boolean; mistake: string | null };
}

/** `pipeline.classroom` (docs/api.md). */
export interface ClassroomApi {
  /** Start a class from this page (it then drives it): its code and the link students open. */
  start(): Promise<{ code: string; joinUrl: string }>;
  /**
   * This page's part: teacher, student or none; the class's code (a teacher's page), whether following (a student's),
   * how many students are connected (a teacher's).
   */
  status(): {
    role: 'teacher' | 'student' | null;
    code: string | null;
    following: boolean;
    connected: number | null;
    locked: boolean;
    /** Whether the class is paused (every student's page shows "Eyes on the teacher"). */
    paused: boolean;
    /** The teacher's page: the link students open (from an address their devices can reach). */
    joinUrl: string | null;
  };
  /** The teacher's page: ask the class the exercise of a practice link (`pixel:42:2`); every page poses it. */
  ask(exercise: string): Question;
  /** The teacher's page: the answers to the question asked, each with its verdict. */
  answers(): ClassAnswerEntry[];
  /** The teacher's page: pause every student's page ("Eyes on the teacher": no input until `resume()`). */
  pause(): void;
  resume(): void;
  /** The teacher's page: show the class one answer (an entry's `id` of `answers()`), without its name, until `clear()`. */
  show(id: string): void;
  clear(): void;
}

/** A judged answer as the API gives it: its mistakes by id. */
export const answerEntry = ({
  from,
  nickname,
  answer,
  correct,
  at,
  mistake,
  attempts,
  firstJudged,
}: JudgedAnswer): ClassAnswerEntry => ({
  id: answerId(from),
  nickname,
  answer,
  correct,
  at,
  mistake: mistake?.id ?? null,
  attempts,
  first: { answer: firstJudged.answer, correct: firstJudged.correct, mistake: firstJudged.mistake?.id ?? null },
});
