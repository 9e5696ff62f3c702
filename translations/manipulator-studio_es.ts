<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="es">
<context>
    <name>Export</name>
    <message>
        <source>CSV (*.csv);;Markdown (*.md);;LaTeX (*.tex);;Text (*.txt)</source>
        <translation>CSV (*.csv);;Markdown (*.md);;LaTeX (*.tex);;Texto (*.txt)</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>No se puede escribir %1: %2</translation>
    </message>
</context>
<context>
    <name>Number</name>
    <message>
        <source>undefined</source>
        <translation>indefinido</translation>
    </message>
</context>
<context>
    <name>Problem</name>
    <message>
        <source>is not a number (NaN)</source>
        <translation>no es un número (NaN)</translation>
    </message>
    <message>
        <source>is infinite</source>
        <translation>es infinito</translation>
    </message>
    <message>
        <source>rotation part is not a proper rotation matrix</source>
        <translation>la parte de rotación no es una matriz de rotación propia</translation>
    </message>
    <message>
        <source>is not symmetric (ixy, ixz, iyz must equal iyx, izx, izy)</source>
        <translation>no es simétrico (ixy, ixz, iyz deben ser iguales a iyx, izx, izy)</translation>
    </message>
    <message>
        <source>is not positive semi-definite (smallest principal moment %1 kg m² is negative)</source>
        <translation>no es semidefinido positivo (el menor momento principal, %1 kg m², es negativo)</translation>
    </message>
    <message>
        <source>violates the triangle inequality of principal moments: %1 &gt; %2 + %3 kg m², which no body can have</source>
        <translation>viola la desigualdad triangular de los momentos principales: %1 &gt; %2 + %3 kg m², que ningún cuerpo puede tener</translation>
    </message>
    <message>
        <source>the robot has no joints</source>
        <translation>el robot no tiene articulaciones</translation>
    </message>
    <message>
        <source>the robot has %1 joints; at most %2 are supported</source>
        <translation>el robot tiene %1 articulaciones; se admiten como máximo %2</translation>
    </message>
    <message>
        <source>there are %1 links for %2 joints; each joint needs one link</source>
        <translation>hay %1 eslabones para %2 articulaciones; cada articulación necesita un eslabón</translation>
    </message>
    <message>
        <source>must be +1 or -1, not %1</source>
        <translation>debe ser +1 o -1, no %1</translation>
    </message>
    <message>
        <source>a revolute joint&apos;s theta is its variable (sign*q + offset); put the constant angle in offset</source>
        <translation>el theta de una articulación rotacional es su variable (signo*q + desfase); ponga el ángulo constante en el desfase</translation>
    </message>
    <message>
        <source>a prismatic joint&apos;s d is its variable (sign*q + offset); put the constant length in offset</source>
        <translation>la d de una articulación prismática es su variable (signo*q + desfase); ponga la longitud constante en el desfase</translation>
    </message>
    <message>
        <source>lower limit %1 is above upper limit %2</source>
        <translation>el límite inferior %1 está por encima del límite superior %2</translation>
    </message>
    <message>
        <source>is negative (%1 kg)</source>
        <translation>es negativa (%1 kg)</translation>
    </message>
    <message>
        <source>constrains no component</source>
        <translation>no restringe ninguna componente</translation>
    </message>
    <message>
        <source>constrains orientation but the waypoint has no rpy</source>
        <translation>restringe la orientación pero el punto de paso no tiene rpy</translation>
    </message>
    <message>
        <source>must be positive</source>
        <translation>debe ser positiva</translation>
    </message>
    <message>
        <source>no quantity is free</source>
        <translation>ninguna magnitud está libre</translation>
    </message>
    <message>
        <source>there is no joint %1</source>
        <translation>no existe la articulación %1</translation>
    </message>
    <message>
        <source>the bounds %1 and %2 must be finite with lower &lt;= upper</source>
        <translation>los límites %1 y %2 deben ser finitos con inferior &lt;= superior</translation>
    </message>
    <message>
        <source>is %1; it must be at least %2</source>
        <translation>es %1; debe ser al menos %2</translation>
    </message>
    <message>
        <source>the weight %1 must be finite and not negative</source>
        <translation>el peso %1 debe ser finito y no negativo</translation>
    </message>
    <message>
        <source>the task has no waypoints</source>
        <translation>la tarea no tiene puntos de paso</translation>
    </message>
    <message>
        <source>only EvoNorm runs can be continued</source>
        <translation>solo las ejecuciones de EvoNorm pueden continuarse</translation>
    </message>
    <message>
        <source>expected x,y,z or x,y,z,roll,pitch,yaw</source>
        <translation>se esperaba x,y,z o x,y,z,alabeo,cabeceo,guiñada</translation>
    </message>
    <message>
        <source>%1 generations are not more than the %2 already run; raise Generations</source>
        <translation>%1 generaciones no son más que las %2 ya ejecutadas; aumente Generaciones</translation>
    </message>
    <message>
        <source>is %1; more than %2 is not a physical robot</source>
        <translation>es %1; más de %2 no es un robot físico</translation>
    </message>
    <message>
        <source>is %1 bytes long; at most %2 are allowed</source>
        <translation>mide %1 bytes; se permiten como máximo %2</translation>
    </message>
    <message>
        <source>the task has %1 waypoints; at most %2 are supported</source>
        <translation>la tarea tiene %1 puntos de paso; se admiten como máximo %2</translation>
    </message>
    <message>
        <source>the checkpoint does not belong to this run (it was edited or mixed up)</source>
        <translation>el punto de control no pertenece a esta ejecución (fue editado o confundido)</translation>
    </message>
    <message>
        <source>must not be negative (%1)</source>
        <translation>no debe ser negativo (%1)</translation>
    </message>
    <message>
        <source>has %1 shapes; at most %2 are allowed</source>
        <translation>tiene %1 formas; se admiten como mucho %2</translation>
    </message>
    <message>
        <source>joint %1</source>
        <translation>articulación %1</translation>
    </message>
    <message>
        <source>link %1</source>
        <translation>eslabón %1</translation>
    </message>
    <message>
        <source>waypoint %1</source>
        <translation>punto de paso %1</translation>
    </message>
    <message>
        <source>robot %1</source>
        <translation>robot %1</translation>
    </message>
    <message>
        <source>shape %1</source>
        <translation>forma %1</translation>
    </message>
    <message>
        <source>the GCI is a term of the weighted fitness and an objective of NSGA-II; the thesis&apos; fitness (Eq. 3.3.2) has none</source>
        <translation>el GCI es un término de la aptitud ponderada y un objetivo de NSGA-II; la aptitud de la tesis (Ec. 3.3.2) no lo tiene</translation>
    </message>
    <message>
        <source>the box&apos;s max corner must be above its min corner in x, y and z</source>
        <translation>la esquina máxima de la caja debe estar por encima de su esquina mínima en x, y y z</translation>
    </message>
    <message>
        <source>has %1 segments; a path through these waypoints needs %2</source>
        <translation>tiene %1 segmentos; un camino por estos puntos de paso necesita %2</translation>
    </message>
    <message>
        <source>path mode needs the weighted fitness or NSGA-II; the thesis&apos; fitness (Eq. 3.3.2) has no path term</source>
        <translation>el modo camino necesita la aptitud ponderada o NSGA-II; la aptitud de la tesis (Ec. 3.3.2) no tiene término de camino</translation>
    </message>
    <message>
        <source>path mode needs the task&apos;s path: give its segments (the Trajectory dock)</source>
        <translation>el modo camino necesita el camino de la tarea: indique sus segmentos (panel Trayectoria)</translation>
    </message>
    <message>
        <source>a blend joins a LIN segment to the LIN segment after it</source>
        <translation>una transición une un segmento LIN con el segmento LIN siguiente</translation>
    </message>
    <message>
        <source>there are %1 drive entries for %2 joints; give one per joint</source>
        <translation>hay %1 entradas de accionamiento para %2 articulaciones; indique una por articulación</translation>
    </message>
    <message>
        <source>the peak torque %1 is below the continuous (rated) torque %2</source>
        <translation>el par de pico %1 es inferior al par continuo (nominal) %2</translation>
    </message>
    <message>
        <source>must be above 0 and at most 1, not %1</source>
        <translation>debe ser mayor que 0 y como máximo 1, no %1</translation>
    </message>
    <message>
        <source>the envelope&apos;s speeds must start at 0 and increase from point to point</source>
        <translation>las velocidades de la envolvente deben empezar en 0 y crecer de un punto al siguiente</translation>
    </message>
    <message>
        <source>a screw drives a prismatic joint and a rotary gearbox a revolute one; this gearbox does not fit its joint</source>
        <translation>un husillo acciona una articulación prismática y un reductor rotativo una rotacional; este reductor no corresponde a su articulación</translation>
    </message>
    <message>
        <source>is frame %1; the frames are 0 (the base) to %2</source>
        <translation>es el sistema %1; los sistemas van de 0 (la base) a %2</translation>
    </message>
    <message>
        <source>drive sizing needs path mode: the drives are sized on the path</source>
        <translation>el dimensionado de accionamientos necesita el modo camino: los accionamientos se dimensionan sobre el camino</translation>
    </message>
    <message>
        <source>the drive catalogue has no motor and gearbox for some joint&apos;s kind</source>
        <translation>el catálogo de accionamientos no tiene motor y reductor para el tipo de alguna articulación</translation>
    </message>
    <message>
        <source>a choice needs at least one value</source>
        <translation>una elección necesita al menos un valor</translation>
    </message>
    <message>
        <source>%1 is not a value this choice can take</source>
        <translation>%1 no es un valor que esta elección pueda tomar</translation>
    </message>
    <message>
        <source>the option &quot;free&quot; needs the quantity to be free with bounds</source>
        <translation>la opción «free» necesita que la magnitud esté libre con límites</translation>
    </message>
    <message>
        <source>is chosen twice</source>
        <translation>se elige dos veces</translation>
    </message>
    <message>
        <source>a structure with %1 joints cannot meet the task&apos;s %2 constrained components</source>
        <translation>una estructura de %1 articulaciones no puede cumplir las %2 componentes restringidas de la tarea</translation>
    </message>
    <message>
        <source>the structure&apos;s terms belong to the weighted fitness and NSGA-II; the thesis&apos; fitness (Eq. 3.3.2) has none</source>
        <translation>los términos de la estructura pertenecen a la aptitud ponderada y a NSGA-II; la aptitud de la tesis (Ec. 3.3.2) no los tiene</translation>
    </message>
    <message>
        <source>CMA-ES has no discrete variables; choose the structure with EvoNorm or NSGA-II</source>
        <translation>CMA-ES no tiene variables discretas; elija la estructura con EvoNorm o NSGA-II</translation>
    </message>
    <message>
        <source>lists %1 values; at most %2 are allowed</source>
        <translation>enumera %1 valores; se admiten como máximo %2</translation>
    </message>
    <message>
        <source>the run needs about %1 GiB of memory and this machine has %2 GiB; choose a smaller population</source>
        <translation>la ejecución necesita unos %1 GiB de memoria y esta máquina tiene %2 GiB; elija una población menor</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <source>robot &apos;%1&apos;: %2</source>
        <translation>robot «%1»: %2</translation>
    </message>
    <message>
        <source>generation</source>
        <translation>generación</translation>
    </message>
</context>
<context>
    <name>TableHeader</name>
    <message>
        <source>Name</source>
        <translation>Nombre</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Tipo</translation>
    </message>
    <message>
        <source>θ</source>
        <translation>θ</translation>
    </message>
    <message>
        <source>d</source>
        <translation>d</translation>
    </message>
    <message>
        <source>a</source>
        <translation>a</translation>
    </message>
    <message>
        <source>α</source>
        <translation>α</translation>
    </message>
    <message>
        <source>Sign</source>
        <translation>Signo</translation>
    </message>
    <message>
        <source>Offset</source>
        <translation>Desfase</translation>
    </message>
    <message>
        <source>Lower limit</source>
        <translation>Límite inferior</translation>
    </message>
    <message>
        <source>Upper limit</source>
        <translation>Límite superior</translation>
    </message>
    <message>
        <source>Mass</source>
        <translation>Masa</translation>
    </message>
    <message>
        <source>COM x</source>
        <translation>CM x</translation>
    </message>
    <message>
        <source>COM y</source>
        <translation>CM y</translation>
    </message>
    <message>
        <source>COM z</source>
        <translation>CM z</translation>
    </message>
    <message>
        <source>Ixx</source>
        <translation>Ixx</translation>
    </message>
    <message>
        <source>Iyy</source>
        <translation>Iyy</translation>
    </message>
    <message>
        <source>Izz</source>
        <translation>Izz</translation>
    </message>
    <message>
        <source>Ixy</source>
        <translation>Ixy</translation>
    </message>
    <message>
        <source>Ixz</source>
        <translation>Ixz</translation>
    </message>
    <message>
        <source>Iyz</source>
        <translation>Iyz</translation>
    </message>
    <message>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <source>y</source>
        <translation>y</translation>
    </message>
    <message>
        <source>z</source>
        <translation>z</translation>
    </message>
    <message>
        <source>Roll</source>
        <translation>Alabeo</translation>
    </message>
    <message>
        <source>Pitch</source>
        <translation>Cabeceo</translation>
    </message>
    <message>
        <source>Yaw</source>
        <translation>Guiñada</translation>
    </message>
    <message>
        <source>Constrained</source>
        <translation>Restringidos</translation>
    </message>
    <message>
        <source>Tolerance</source>
        <translation>Tolerancia</translation>
    </message>
    <message>
        <source>Orientation tolerance</source>
        <translation>Tolerancia de orientación</translation>
    </message>
    <message>
        <source>Max speed</source>
        <translation>Velocidad máx.</translation>
    </message>
    <message>
        <source>Max effort</source>
        <translation>Esfuerzo máx.</translation>
    </message>
</context>
<context>
    <name>TableModel</name>
    <message>
        <source>revolute</source>
        <translation>rotacional</translation>
    </message>
    <message>
        <source>prismatic</source>
        <translation>prismática</translation>
    </message>
    <message>
        <source>This is the joint variable q; its constant part is the offset.</source>
        <translation>Esta es la variable articular q; su parte constante es el desfase.</translation>
    </message>
</context>
<context>
    <name>ms::ui::AnalysisModel</name>
    <message>
        <source>reached</source>
        <translation>alcanzado</translation>
    </message>
    <message>
        <source>unreachable</source>
        <translation>inalcanzable</translation>
    </message>
    <message>
        <source>joint limit</source>
        <translation>límite articular</translation>
    </message>
    <message>
        <source>singular</source>
        <translation>singular</translation>
    </message>
    <message>
        <source>condition number</source>
        <translation>número de condición</translation>
    </message>
    <message>
        <source>kinematic manipulability</source>
        <translation>manipulabilidad cinemática</translation>
    </message>
    <message>
        <source>force manipulability</source>
        <translation>manipulabilidad de fuerza</translation>
    </message>
    <message>
        <source>minimum singular value</source>
        <translation>mínimo valor singular</translation>
    </message>
    <message>
        <source>dynamic manipulability</source>
        <translation>manipulabilidad dinámica</translation>
    </message>
    <message>
        <source>dynamic isotropy</source>
        <translation>isotropía dinámica</translation>
    </message>
    <message>
        <source>condition number (Frobenius)</source>
        <translation>número de condición (Frobenius)</translation>
    </message>
    <message>
        <source>inverse condition number</source>
        <translation>inverso del número de condición</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Estado</translation>
    </message>
    <message>
        <source>Position error [%1]</source>
        <translation>Error de posición [%1]</translation>
    </message>
    <message>
        <source>Orientation error [%1]</source>
        <translation>Error de orientación [%1]</translation>
    </message>
</context>
<context>
    <name>ms::ui::AnalysisPanel</name>
    <message>
        <source>No analysis yet.</source>
        <translation>Aún no hay análisis.</translation>
    </message>
    <message>
        <source>Pose at waypoint:</source>
        <translation>Postura en el punto:</translation>
    </message>
    <message>
        <source>Plot:</source>
        <translation>Gráfica:</translation>
    </message>
    <message>
        <source>Analysing…</source>
        <translation>Analizando…</translation>
    </message>
    <message>
        <source>Analysis failed: %1</source>
        <translation>El análisis falló: %1</translation>
    </message>
    <message>
        <source>The task has no waypoints: add some in the Task dock.</source>
        <translation>La tarea no tiene puntos de paso: añádalos en el panel Tarea.</translation>
    </message>
    <message>
        <source>%1: %2 of %3 waypoints reached.</source>
        <translation>%1: %2 de %3 puntos de paso alcanzados.</translation>
    </message>
    <message>
        <source>Characteristic length L = %1 m.</source>
        <translation>Longitud característica L = %1 m.</translation>
    </message>
    <message>
        <source>The task Jacobian is singular at %1 of the waypoints (CN infinite, KM zero).</source>
        <translation>La jacobiana de la tarea es singular en %1 de los puntos de paso (CN infinito, KM cero).</translation>
    </message>
    <message>
        <source>DM is undefined: M(q) is singular (a joint moves no inertia).</source>
        <translation>DM está indefinida: M(q) es singular (una articulación no mueve inercia).</translation>
    </message>
    <message>
        <source>Nothing to plot: %1 is infinite or undefined at every waypoint.</source>
        <translation>Nada que graficar: %1 es infinito o indefinido en todos los puntos de paso.</translation>
    </message>
    <message>
        <source>waypoint</source>
        <translation>punto de paso</translation>
    </message>
    <message>
        <source>%1 of %2</source>
        <translation>%1 de %2</translation>
    </message>
    <message>
        <source>IK in closed form, every branch (%1).</source>
        <translation>Cinemática inversa en forma cerrada, todas las ramas (%1).</translation>
    </message>
    <message>
        <source>IK in closed form at %1 of %2 waypoints (%3), numeric at the others.</source>
        <translation>Cinemática inversa en forma cerrada en %1 de %2 puntos de paso (%3), numérica en los demás.</translation>
    </message>
    <message>
        <source>Numeric IK: these waypoints&apos; rows have no finite solution set for this arm (redundant).</source>
        <translation>Cinemática inversa numérica: las filas de estos puntos de paso no tienen un conjunto finito de soluciones para este brazo (redundante).</translation>
    </message>
    <message>
        <source>Numeric IK (no closed form for this structure).</source>
        <translation>Cinemática inversa numérica (no hay forma cerrada para esta estructura).</translation>
    </message>
</context>
<context>
    <name>ms::ui::CampaignDialog</name>
    <message>
        <source>pending</source>
        <translation>pendiente</translation>
    </message>
    <message>
        <source>running</source>
        <translation>en ejecución</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>interrumpido</translation>
    </message>
    <message>
        <source>finished</source>
        <translation>terminado</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>fallido</translation>
    </message>
    <message>
        <source>undefined</source>
        <translation>indefinido</translation>
    </message>
    <message>
        <source>Design Campaign</source>
        <translation>Campaña de diseño</translation>
    </message>
    <message>
        <source>&amp;Refresh</source>
        <translation>&amp;Actualizar</translation>
    </message>
    <message>
        <source>&amp;Add to Project and Compare</source>
        <translation>&amp;Añadir al proyecto y comparar</translation>
    </message>
    <message>
        <source>Adds the selected finished jobs&apos; designed robots to the project (one undo step) and compares them in the Comparison dock, on the project&apos;s task</source>
        <translation>Añade al proyecto los robots diseñados de los trabajos terminados seleccionados (un solo paso de deshacer) y los compara en el panel Comparación, sobre la tarea del proyecto</translation>
    </message>
    <message>
        <source>%1 is neither a campaign folder (with manifest.json) nor a merged summary (with summary.json).</source>
        <translation>%1 no es ni una carpeta de campaña (con manifest.json) ni un resumen combinado (con summary.json).</translation>
    </message>
    <message>
        <source>Design Campaign %1</source>
        <translation>Campaña de diseño %1</translation>
    </message>
    <message>
        <source>Cannot read the campaign again: %1</source>
        <translation>No se puede volver a leer la campaña: %1</translation>
    </message>
    <message>
        <source>Job</source>
        <translation>Trabajo</translation>
    </message>
    <message>
        <source>State</source>
        <translation>Estado</translation>
    </message>
    <message>
        <source>Generations</source>
        <translation>Generaciones</translation>
    </message>
    <message>
        <source>Reached</source>
        <translation>Alcanzados</translation>
    </message>
    <message>
        <source>QEP</source>
        <translation>QEP</translation>
    </message>
    <message>
        <source>Fitness</source>
        <translation>Aptitud</translation>
    </message>
    <message>
        <source>Message</source>
        <translation>Mensaje</translation>
    </message>
    <message>
        <source>Campaign &apos;%1&apos; in %2 (%3): %4 jobs, %5. The best finished value of each column is bold.</source>
        <translation>Campaña «%1» en %2 (%3): %4 trabajos, %5. El mejor valor terminado de cada columna va en negrita.</translation>
    </message>
    <message>
        <source>campaign folder</source>
        <translation>carpeta de campaña</translation>
    </message>
    <message>
        <source>merged summary</source>
        <translation>resumen combinado</translation>
    </message>
    <message>
        <source>&amp;Add %1 to Project and Compare</source>
        <translation>&amp;Añadir %1 al proyecto y comparar</translation>
    </message>
</context>
<context>
    <name>ms::ui::ComparisonModel</name>
    <message>
        <source>%1
(%2 of %3 reached)</source>
        <translation>%1
(%2 de %3 alcanzados)</translation>
    </message>
    <message>
        <source>Waypoint</source>
        <translation>Punto de paso</translation>
    </message>
    <message>
        <source>Index</source>
        <translation>Índice</translation>
    </message>
    <message>
        <source>Better</source>
        <translation>Mejor</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>media</translation>
    </message>
    <message>
        <source>lower ↓</source>
        <translation>menor ↓</translation>
    </message>
    <message>
        <source>higher ↑</source>
        <translation>mayor ↑</translation>
    </message>
    <message>
        <source>none</source>
        <translation>ninguno</translation>
    </message>
    <message>
        <source>best of the robots</source>
        <translation>el mejor de los robots</translation>
    </message>
    <message>
        <source>path</source>
        <translation>camino</translation>
    </message>
    <message>
        <source>%1: its time mean along the path</source>
        <translation>%1: su media temporal a lo largo del camino</translation>
    </message>
    <message>
        <source>feasible</source>
        <translation>factible</translation>
    </message>
    <message>
        <source>duration [s]</source>
        <translation>duración [s]</translation>
    </message>
    <message>
        <source>%1 mean</source>
        <translation>media de %1</translation>
    </message>
    <message>
        <source>not planned</source>
        <translation>no planificado</translation>
    </message>
    <message>
        <source>yes</source>
        <translation>sí</translation>
    </message>
    <message numerus="yes">
        <source>no: %n event(s)</source>
        <translation>
            <numerusform>no: %n evento</numerusform>
            <numerusform>no: %n eventos</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ms::ui::ComparisonView</name>
    <message>
        <source>Export Table…</source>
        <translation>Exportar tabla…</translation>
    </message>
    <message>
        <source>Robots to compare:</source>
        <translation>Robots a comparar:</translation>
    </message>
    <message>
        <source>Export Comparison</source>
        <translation>Exportar comparación</translation>
    </message>
    <message>
        <source>The task has no waypoints.</source>
        <translation>La tarea no tiene puntos de paso.</translation>
    </message>
    <message>
        <source>Tick the robots to compare.</source>
        <translation>Marque los robots que desea comparar.</translation>
    </message>
    <message numerus="yes">
        <source>Analysing %n robot(s)…</source>
        <translation>
            <numerusform>Analizando %n robot…</numerusform>
            <numerusform>Analizando %n robots…</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot compare: %1</source>
        <translation>No se puede comparar: %1</translation>
    </message>
    <message>
        <source>The best value of each row is in bold on green; only robots that reach a waypoint compete there. Means are over the reached waypoints.</source>
        <translation>El mejor valor de cada fila aparece en negrita sobre fondo verde; en cada punto de paso solo compiten los robots que lo alcanzan. Las medias se calculan sobre los puntos de paso alcanzados.</translation>
    </message>
</context>
<context>
    <name>ms::ui::DesignController</name>
    <message>
        <source>A design run is already active.</source>
        <translation>Ya hay una ejecución de diseño activa.</translation>
    </message>
</context>
<context>
    <name>ms::ui::DesignPanel</name>
    <message>
        <source>The run failed: %1</source>
        <translation>La ejecución falló: %1</translation>
    </message>
    <message>
        <source>Design run failed: %1</source>
        <translation>La ejecución de diseño falló: %1</translation>
    </message>
    <message>
        <source>EvoNorm (the thesis)</source>
        <translation>EvoNorm (la tesis)</translation>
    </message>
    <message>
        <source>NSGA-II (Pareto front)</source>
        <translation>NSGA-II (frente de Pareto)</translation>
    </message>
    <message>
        <source>CMA-ES</source>
        <translation>CMA-ES</translation>
    </message>
    <message>
        <source>Thesis, Eq. 3.3.2</source>
        <translation>Tesis, ec. 3.3.2</translation>
    </message>
    <message>
        <source>Weighted log indices</source>
        <translation>Índices logarítmicos ponderados</translation>
    </message>
    <message>
        <source>The thesis&apos; fitness stops telling designs apart once QEP is 0; the weighted form keeps rewarding the indices.</source>
        <translation>La aptitud de la tesis deja de distinguir entre diseños cuando QEP es 0; la forma ponderada sigue premiando los índices.</translation>
    </message>
    <message>
        <source>all cores</source>
        <translation>todos los núcleos</translation>
    </message>
    <message>
        <source>Seed with the template</source>
        <translation>Sembrar con la plantilla</translation>
    </message>
    <message>
        <source>&amp;Template:</source>
        <translation>&amp;Plantilla:</translation>
    </message>
    <message>
        <source>&amp;Algorithm:</source>
        <translation>&amp;Algoritmo:</translation>
    </message>
    <message>
        <source>&amp;Fitness:</source>
        <translation>Ap&amp;titud:</translation>
    </message>
    <message>
        <source>&amp;Population:</source>
        <translation>P&amp;oblación:</translation>
    </message>
    <message>
        <source>&amp;Generations:</source>
        <translation>&amp;Generaciones:</translation>
    </message>
    <message>
        <source>S&amp;eed:</source>
        <translation>&amp;Semilla:</translation>
    </message>
    <message>
        <source>T&amp;hreads:</source>
        <translation>&amp;Hilos:</translation>
    </message>
    <message>
        <source>Design space</source>
        <translation>Espacio de diseño</translation>
    </message>
    <message>
        <source>Indices</source>
        <translation>Índices</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Iniciar</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pausar</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Detener</translation>
    </message>
    <message>
        <source>Continue</source>
        <translation>Continuar</translation>
    </message>
    <message>
        <source>Continue the project&apos;s stopped EvoNorm run up to Generations</source>
        <translation>Continuar la ejecución de EvoNorm detenida del proyecto hasta el valor de Generaciones</translation>
    </message>
    <message>
        <source>Add Best Design to Project</source>
        <translation>Añadir el mejor diseño al proyecto</translation>
    </message>
    <message>
        <source>Choose a template robot and press Start.</source>
        <translation>Elija un robot plantilla y pulse Iniciar.</translation>
    </message>
    <message>
        <source>design space: no quantity is free</source>
        <translation>espacio de diseño: ninguna magnitud es libre</translation>
    </message>
    <message>
        <source>; Continue runs it further</source>
        <translation>; «Continuar» la prolonga</translation>
    </message>
    <message>
        <source>Choose a template robot first.</source>
        <translation>Elija primero un robot plantilla.</translation>
    </message>
    <message>
        <source>Running…</source>
        <translation>Ejecutando…</translation>
    </message>
    <message>
        <source>Design run started: %1 from &apos;%2&apos;, %3 x %4, seed %5</source>
        <translation>Ejecución de diseño iniciada: %1 a partir de «%2», %3 x %4, semilla %5</translation>
    </message>
    <message>
        <source>The project has no stopped EvoNorm run to continue.</source>
        <translation>El proyecto no tiene ninguna ejecución de EvoNorm detenida que continuar.</translation>
    </message>
    <message>
        <source>The run&apos;s template robot &apos;%1&apos; is no longer in the project.</source>
        <translation>El robot plantilla de la ejecución, «%1», ya no está en el proyecto.</translation>
    </message>
    <message>
        <source>Continuing…</source>
        <translation>Continuando…</translation>
    </message>
    <message>
        <source>Design run continued to %1 generations</source>
        <translation>Ejecución de diseño continuada hasta %1 generaciones</translation>
    </message>
    <message numerus="yes">
        <source>Stopped after %n generation(s). </source>
        <translation>
            <numerusform>Detenida tras %n generación. </numerusform>
            <numerusform>Detenida tras %n generaciones. </numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Finished %n generation(s). </source>
        <translation>
            <numerusform>Se completó %n generación. </numerusform>
            <numerusform>Se completaron %n generaciones. </numerusform>
        </translation>
    </message>
    <message>
        <source>Best fitness %1, QEP %2.</source>
        <translation>Mejor aptitud %1, QEP %2.</translation>
    </message>
    <message>
        <source>Record Design Run</source>
        <translation>Registrar la ejecución de diseño</translation>
    </message>
    <message>
        <source>There is no design to add yet.</source>
        <translation>Aún no hay ningún diseño que añadir.</translation>
    </message>
    <message>
        <source>Add Designed Robot</source>
        <translation>Añadir robot diseñado</translation>
    </message>
    <message>
        <source>Added the robot &apos;%1&apos; to the project</source>
        <translation>Se añadió el robot «%1» al proyecto</translation>
    </message>
    <message>
        <source>Design run in progress</source>
        <translation>Ejecución de diseño en curso</translation>
    </message>
    <message>
        <source>A design run is in progress. Stop it? The best design so far is kept in the project.</source>
        <translation>Hay una ejecución de diseño en curso. ¿Detenerla? El mejor diseño obtenido hasta ahora se conserva en el proyecto.</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Reanudar</translation>
    </message>
    <message>
        <source>Add the Selected Design to Project</source>
        <translation>Añadir el diseño seleccionado al proyecto</translation>
    </message>
    <message>
        <source>paused</source>
        <translation>en pausa</translation>
    </message>
    <message>
        <source>ETA %1 s</source>
        <translation>tiempo restante %1 s</translation>
    </message>
    <message>
        <source>Generation %1 of %2 · best fitness %3 · QEP %4 · %5 of %6 waypoints · %7 designs/s · %8</source>
        <translation>Generación %1 de %2 · mejor aptitud %3 · QEP %4 · %5 de %6 puntos de paso · %7 diseños/s · %8</translation>
    </message>
    <message>
        <source>Runs</source>
        <translation>Ejecuciones</translation>
    </message>
    <message>
        <source>Run %1: settings only.</source>
        <translation>Ejecución %1: solo la configuración.</translation>
    </message>
    <message numerus="yes">
        <source>Run %1: %n generation(s)%2.</source>
        <translation>
            <numerusform>Ejecución %1: %n generación%2.</numerusform>
            <numerusform>Ejecución %1: %n generaciones%2.</numerusform>
        </translation>
    </message>
    <message>
        <source>Run %1 is not usable: %2</source>
        <translation>La ejecución %1 no se puede usar: %2</translation>
    </message>
    <message>
        <source>Run %1 is running; stop it first.</source>
        <translation>La ejecución %1 está en curso; deténgala primero.</translation>
    </message>
    <message>
        <source>Delete Design Run %1</source>
        <translation>Eliminar la ejecución de diseño %1</translation>
    </message>
    <message>
        <source>Deleted design run %1</source>
        <translation>Eliminada la ejecución de diseño %1</translation>
    </message>
    <message>
        <source>Run %1: %2</source>
        <translation>Ejecución %1: %2</translation>
    </message>
    <message>
        <source>The selected runs have no designed robot to compare.</source>
        <translation>Las ejecuciones seleccionadas no tienen robot diseñado que comparar.</translation>
    </message>
    <message>
        <source>run %1: best fitness</source>
        <translation>ejecución %1: mejor aptitud</translation>
    </message>
    <message>
        <source>GCI over the workspace</source>
        <translation>GCI sobre el espacio de trabajo</translation>
    </message>
    <message>
        <source>Gosselin and Angeles&apos; global conditioning index (the mean of 1/CN over joint space, in the task region when the task has one): a term of the weighted fitness and an objective of NSGA-II</source>
        <translation>Índice de condicionamiento global de Gosselin y Angeles (la media de 1/CN sobre el espacio articular, en la región de la tarea si la tiene): un término de la aptitud ponderada y un objetivo de NSGA-II</translation>
    </message>
    <message>
        <source>weight </source>
        <translation>peso </translation>
    </message>
    <message>
        <source> samples</source>
        <translation> muestras</translation>
    </message>
    <message>
        <source>Joint-space samples per design</source>
        <translation>Muestras del espacio articular por diseño</translation>
    </message>
    <message>
        <source>Judge each design on the task&apos;s timed path</source>
        <translation>Juzgar cada diseño en el camino temporizado de la tarea</translation>
    </message>
    <message>
        <source>A feasible path (no branch jump, singularity or limit) becomes a constraint of the weighted fitness or an objective of NSGA-II, and the indices are the path&apos;s time means (the Trajectory dock shows the path)</source>
        <translation>Un camino factible (sin saltos de rama, singularidades ni límites) pasa a ser una restricción de la aptitud ponderada o un objetivo de NSGA-II, y los índices son las medias temporales del camino (el panel Trayectoria muestra el camino)</translation>
    </message>
    <message>
        <source>time step </source>
        <translation>paso de tiempo </translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Size drives, minimise</source>
        <translation>Dimensionar accionamientos, minimizar</translation>
    </message>
    <message>
        <source>Path mode: each design&apos;s lightest drives from the bundled catalogue that pass every check with a 20 % margin; their total mass or worst utilisation becomes a term of the weighted fitness or an objective of NSGA-II</source>
        <translation>Modo camino: los accionamientos más ligeros del catálogo incluido que superan todas las comprobaciones con un margen del 20 % para cada diseño; su masa total o su peor utilización pasa a ser un término de la aptitud ponderada o un objetivo de NSGA-II</translation>
    </message>
    <message>
        <source>drive mass</source>
        <translation>masa de accionamientos</translation>
    </message>
    <message>
        <source>worst utilisation</source>
        <translation>peor utilización</translation>
    </message>
    <message>
        <source>Cannot read the run&apos;s drive catalogue: %1</source>
        <translation>No se puede leer el catálogo de accionamientos de la ejecución: %1</translation>
    </message>
    <message>
        <source>prefer fewer joints</source>
        <translation>preferir menos articulaciones</translation>
    </message>
    <message>
        <source>prefer closed-form IK</source>
        <translation>preferir CI en forma cerrada</translation>
    </message>
    <message>
        <source>Structure</source>
        <translation>Estructura</translation>
    </message>
    <message>
        <source>Export Structure Table</source>
        <translation>Exportar la tabla de estructuras</translation>
    </message>
    <message>
        <source>Add Generic Arm</source>
        <translation>Añadir brazo genérico</translation>
    </message>
    <message>
        <source>Added the generic arm &apos;%1&apos; as the design&apos;s template</source>
        <translation>Se añadió el brazo genérico «%1» como plantilla del diseño</translation>
    </message>
    <message>
        <source>There is no structure to add yet.</source>
        <translation>Aún no hay ninguna estructura que añadir.</translation>
    </message>
    <message>
        <source>Add Structure</source>
        <translation>Añadir estructura</translation>
    </message>
    <message>
        <source>as genes</source>
        <translation>como genes</translation>
    </message>
    <message>
        <source>Each joint&apos;s motor and gearbox are genes of the search, checked on the path, instead of the lightest pair sized for each design</source>
        <translation>El motor y el reductor de cada articulación son genes de la búsqueda, comprobados en el camino, en lugar del par más ligero dimensionado para cada diseño</translation>
    </message>
</context>
<context>
    <name>ms::ui::DesignPlots</name>
    <message>
        <source>Best fitness and its QEP per generation</source>
        <translation>Mejor aptitud y su QEP por generación</translation>
    </message>
    <message>
        <source>best fitness</source>
        <translation>mejor aptitud</translation>
    </message>
    <message>
        <source>QEP of the best [m²]</source>
        <translation>QEP del mejor [m²]</translation>
    </message>
    <message>
        <source>Logarithmic scale</source>
        <translation>Escala logarítmica</translation>
    </message>
    <message>
        <source>Convergence</source>
        <translation>Convergencia</translation>
    </message>
    <message>
        <source>lower is better</source>
        <translation>menor es mejor</translation>
    </message>
    <message>
        <source>higher is better</source>
        <translation>mayor es mejor</translation>
    </message>
    <message>
        <source>Indices of the best</source>
        <translation>Índices del mejor</translation>
    </message>
    <message>
        <source>Fitness of each generation</source>
        <translation>Aptitud de cada generación</translation>
    </message>
    <message>
        <source>mean</source>
        <translation>media</translation>
    </message>
    <message>
        <source>standard deviation</source>
        <translation>desviación estándar</translation>
    </message>
    <message>
        <source>Population</source>
        <translation>Población</translation>
    </message>
    <message>
        <source>NSGA-II: the non-dominated designs of the last generation</source>
        <translation>NSGA-II: los diseños no dominados de la última generación</translation>
    </message>
    <message>
        <source>QEP</source>
        <translation>QEP</translation>
    </message>
    <message>
        <source>Click a point to show that design in 3D.</source>
        <translation>Haga clic en un punto para mostrar ese diseño en 3D.</translation>
    </message>
    <message>
        <source>x:</source>
        <translation>x:</translation>
    </message>
    <message>
        <source>y:</source>
        <translation>y:</translation>
    </message>
    <message>
        <source>Pareto front</source>
        <translation>Frente de Pareto</translation>
    </message>
    <message>
        <source>Export Plot…</source>
        <translation>Exportar gráfica…</translation>
    </message>
    <message>
        <source>Export Plot</source>
        <translation>Exportar gráfica</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG drawing (*.svg)</source>
        <translation>Imagen PNG (*.png);;Dibujo SVG (*.svg)</translation>
    </message>
    <message>
        <source>The best fitness is not positive: the convergence plot is now linear.</source>
        <translation>La mejor aptitud no es positiva: la gráfica de convergencia pasa a ser lineal.</translation>
    </message>
    <message>
        <source>QEP %1</source>
        <translation>QEP %1</translation>
    </message>
    <message>
        <source>%1 of %2 waypoints</source>
        <translation>%1 de %2 puntos de paso</translation>
    </message>
    <message numerus="yes">
        <source>%n path event(s)</source>
        <translation>
            <numerusform>%n evento del camino</numerusform>
            <numerusform>%n eventos del camino</numerusform>
        </translation>
    </message>
    <message>
        <source>Design %1 of the front: %2.</source>
        <translation>Diseño %1 del frente: %2.</translation>
    </message>
    <message>
        <source>Cannot write %1</source>
        <translation>No se puede escribir %1</translation>
    </message>
</context>
<context>
    <name>ms::ui::DesignSpaceModel</name>
    <message>
        <source>lower</source>
        <translation>inferior</translation>
    </message>
    <message>
        <source>upper</source>
        <translation>superior</translation>
    </message>
    <message>
        <source>%1: &apos;%2&apos; is not a number</source>
        <translation>%1: «%2» no es un número</translation>
    </message>
    <message>
        <source>%1: the lower bound %2 is above the upper bound %3</source>
        <translation>%1: el límite inferior %2 está por encima del superior %3</translation>
    </message>
    <message>
        <source>%1: a mass cannot be negative</source>
        <translation>%1: una masa no puede ser negativa</translation>
    </message>
    <message>
        <source>Quantity</source>
        <translation>Magnitud</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Valor</translation>
    </message>
    <message>
        <source>Free</source>
        <translation>Libre</translation>
    </message>
    <message>
        <source>Lower</source>
        <translation>Inferior</translation>
    </message>
    <message>
        <source>Upper</source>
        <translation>Superior</translation>
    </message>
    <message>
        <source>prismatic</source>
        <translation>prismática</translation>
    </message>
    <message>
        <source>revolute</source>
        <translation>rotacional</translation>
    </message>
    <message>
        <source>free</source>
        <translation>libre</translation>
    </message>
    <message>
        <source>%1, choices: &apos;%2&apos; is not revolute or prismatic</source>
        <translation>%1, elecciones: «%2» no es rotacional ni prismática</translation>
    </message>
    <message>
        <source>%1, choices: &apos;%2&apos; is not a number</source>
        <translation>%1, elecciones: «%2» no es un número</translation>
    </message>
    <message>
        <source>%1, choices: %2 is not a number of joints from 1 to %3</source>
        <translation>%1, elecciones: %2 no es un número de articulaciones de 1 a %3</translation>
    </message>
    <message>
        <source>%1, choices: at most %2 values</source>
        <translation>%1, elecciones: como máximo %2 valores</translation>
    </message>
    <message>
        <source>Structure-free design: the values the search chooses from, separated by &apos;;&apos; (&quot;free&quot;: the free quantity&apos;s bounds); empty: no choice</source>
        <translation>Diseño sin estructura fija: los valores entre los que elige la búsqueda, separados por «;» («libre»: los límites de la magnitud libre); vacío: sin elección</translation>
    </message>
    <message>
        <source>Choices</source>
        <translation>Elecciones</translation>
    </message>
</context>
<context>
    <name>ms::ui::DrivesPanel</name>
    <message>
        <source>Motor peak</source>
        <translation>Pico motor</translation>
    </message>
    <message>
        <source>Motor RMS</source>
        <translation>RMS motor</translation>
    </message>
    <message>
        <source>Motor speed</source>
        <translation>Velocidad motor</translation>
    </message>
    <message>
        <source>Envelope</source>
        <translation>Envolvente</translation>
    </message>
    <message>
        <source>Gear peak</source>
        <translation>Pico reductor</translation>
    </message>
    <message>
        <source>Gear rated</source>
        <translation>Nominal reductor</translation>
    </message>
    <message>
        <source>Gear speed</source>
        <translation>Velocidad reductor</translation>
    </message>
    <message>
        <source>Load Catalogue…</source>
        <translation>Cargar catálogo…</translation>
    </message>
    <message>
        <source>Add a catalogue file (JSON) to the bundled one; its entries replace bundled ones of the same name</source>
        <translation>Añadir un archivo de catálogo (JSON) al incluido; sus entradas sustituyen a las incluidas del mismo nombre</translation>
    </message>
    <message>
        <source>A drive passes when every utilisation times (1 + margin) is at most 1</source>
        <translation>Un accionamiento es válido cuando cada utilización por (1 + margen) es como máximo 1</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Seconds of holding the last pose added to the cycle (RMS checks)</source>
        <translation>Segundos de mantener la última postura añadidos al ciclo (comprobaciones RMS)</translation>
    </message>
    <message>
        <source>Lightest</source>
        <translation>Más ligero</translation>
    </message>
    <message>
        <source>Cheapest</source>
        <translation>Más barato</translation>
    </message>
    <message>
        <source>Smallest rating</source>
        <translation>Menor par nominal</translation>
    </message>
    <message>
        <source>Size</source>
        <translation>Dimensionar</translation>
    </message>
    <message>
        <source>Choose every joint&apos;s lightest (cheapest, smallest) motor and gearbox that pass every check on the path with the margin</source>
        <translation>Elegir para cada articulación el motor y el reductor más ligeros (baratos, pequeños) que superan todas las comprobaciones sobre el camino con el margen</translation>
    </message>
    <message>
        <source>Remove Drives</source>
        <translation>Quitar accionamientos</translation>
    </message>
    <message>
        <source>Export Table…</source>
        <translation>Exportar tabla…</translation>
    </message>
    <message>
        <source>Joint</source>
        <translation>Articulación</translation>
    </message>
    <message>
        <source>Motor</source>
        <translation>Motor</translation>
    </message>
    <message>
        <source>Gearbox</source>
        <translation>Reductor</translation>
    </message>
    <message>
        <source>Mass [kg]</source>
        <translation>Masa [kg]</translation>
    </message>
    <message>
        <source>Motor and gearbox</source>
        <translation>Motor y reductor</translation>
    </message>
    <message>
        <source>Utilisation: %1 over its rating along the path</source>
        <translation>Utilización: %1 respecto a su valor nominal a lo largo del camino</translation>
    </message>
    <message>
        <source>No plan yet: the drives are checked on the task&apos;s path.</source>
        <translation>Aún no hay plan: los accionamientos se comprueban sobre el camino de la tarea.</translation>
    </message>
    <message>
        <source>Motor side. Black: the peak torque envelope; dashed blue: the continuous torque; green: the path&apos;s operating points; red: points beyond the envelope</source>
        <translation>Lado del motor. Negro: la envolvente de par de pico; azul discontinuo: el par continuo; verde: los puntos de trabajo del camino; rojo: puntos fuera de la envolvente</translation>
    </message>
    <message>
        <source>Margin:</source>
        <translation>Margen:</translation>
    </message>
    <message>
        <source>Dwell:</source>
        <translation>Espera:</translation>
    </message>
    <message>
        <source>Torque-speed of:</source>
        <translation>Par-velocidad de:</translation>
    </message>
    <message>
        <source>Remove the drives</source>
        <translation>Quitar los accionamientos</translation>
    </message>
    <message>
        <source>Load Drive Catalogue</source>
        <translation>Cargar catálogo de accionamientos</translation>
    </message>
    <message>
        <source>Drive catalogues (*.json)</source>
        <translation>Catálogos de accionamientos (*.json)</translation>
    </message>
    <message>
        <source>Export Drive Table</source>
        <translation>Exportar la tabla de accionamientos</translation>
    </message>
    <message>
        <source>Drive catalogue %1 loaded</source>
        <translation>Catálogo de accionamientos %1 cargado</translation>
    </message>
    <message>
        <source>Sizing needs a planned path: give the task a path (Task dock, Path tab).</source>
        <translation>El dimensionado necesita un camino planificado: dé un camino a la tarea (panel Tarea, pestaña Camino).</translation>
    </message>
    <message>
        <source>Cannot size the drives: %1</source>
        <translation>No se pueden dimensionar los accionamientos: %1</translation>
    </message>
    <message>
        <source>Size the drives</source>
        <translation>Dimensionar los accionamientos</translation>
    </message>
    <message numerus="yes">
        <source>Drives sized: %1 kg in all after %n pass(es)</source>
        <translation>
            <numerusform>Accionamientos dimensionados: %1 kg en total tras %n pasada</numerusform>
            <numerusform>Accionamientos dimensionados: %1 kg en total tras %n pasadas</numerusform>
        </translation>
    </message>
    <message>
        <source>Drives sized, but not every joint passes: %1</source>
        <translation>Accionamientos dimensionados, pero no todas las articulaciones los superan: %1</translation>
    </message>
    <message>
        <source>Change the drive of joint %1</source>
        <translation>Cambiar el accionamiento de la articulación %1</translation>
    </message>
    <message numerus="yes">
        <source>Catalogue: %n motor(s)</source>
        <translation>
            <numerusform>Catálogo: %n motor</numerusform>
            <numerusform>Catálogo: %n motores</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n gearbox(es)</source>
        <translation>
            <numerusform>%n reductor</numerusform>
            <numerusform>%n reductores</numerusform>
        </translation>
    </message>
    <message>
        <source>The project has no robot.</source>
        <translation>El proyecto no tiene robot.</translation>
    </message>
    <message>
        <source>No planned path: the drives are checked on the task&apos;s path (Task dock, Path tab).</source>
        <translation>No hay camino planificado: los accionamientos se comprueban sobre el camino de la tarea (panel Tarea, pestaña Camino).</translation>
    </message>
    <message>
        <source>No drives yet: Size chooses them, or pick a motor and a gearbox per joint.</source>
        <translation>Aún no hay accionamientos: Dimensionar los elige, o escoja un motor y un reductor por articulación.</translation>
    </message>
    <message>
        <source>Drives %1 kg in all. Worst: joint %2, %3 at %4 %.</source>
        <translation>Accionamientos: %1 kg en total. Peor: articulación %2, %3 al %4 %.</translation>
    </message>
    <message>
        <source>It fails with the margin %1.</source>
        <translation>No cumple con el margen %1.</translation>
    </message>
    <message>
        <source>(none)</source>
        <translation>(ninguno)</translation>
    </message>
    <message>
        <source> (project)</source>
        <translation> (proyecto)</translation>
    </message>
    <message>
        <source>%1 of %2 (%3)</source>
        <translation>%1 de %2 (%3)</translation>
    </message>
    <message>
        <source>fails with the margin</source>
        <translation>no cumple con el margen</translation>
    </message>
    <message>
        <source>passes</source>
        <translation>cumple</translation>
    </message>
    <message>
        <source>No drive on this joint</source>
        <translation>Sin accionamiento en esta articulación</translation>
    </message>
    <message>
        <source>%1 + %2: motor torque [N m] over speed [rad/s]</source>
        <translation>%1 + %2: par del motor [N m] frente a velocidad [rad/s]</translation>
    </message>
    <message>
        <source>Peak envelope</source>
        <translation>Envolvente de pico</translation>
    </message>
    <message>
        <source>Continuous</source>
        <translation>Continuo</translation>
    </message>
    <message>
        <source>Path</source>
        <translation>Camino</translation>
    </message>
    <message>
        <source>Beyond the envelope</source>
        <translation>Fuera de la envolvente</translation>
    </message>
</context>
<context>
    <name>ms::ui::EditableTableModel</name>
    <message>
        <source>The sign must be +1 or -1, not &quot;%1&quot;.</source>
        <translation>El signo debe ser +1 o -1, no «%1».</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not a number.</source>
        <translation>«%1» no es un número.</translation>
    </message>
</context>
<context>
    <name>ms::ui::FileActions</name>
    <message>
        <source>Cannot open project</source>
        <translation>No se puede abrir el proyecto</translation>
    </message>
    <message>
        <source>Open failed: %1</source>
        <translation>Error al abrir: %1</translation>
    </message>
    <message>
        <source>Opened %1</source>
        <translation>Abierto %1</translation>
    </message>
    <message>
        <source>Open Project</source>
        <translation>Abrir proyecto</translation>
    </message>
    <message>
        <source>Manipulator Studio projects (*.json)</source>
        <translation>Proyectos de Manipulator Studio (*.json)</translation>
    </message>
    <message>
        <source>File changed on disk</source>
        <translation>Archivo cambiado en disco</translation>
    </message>
    <message>
        <source>%1 was changed on disk since it was opened here (by another program or window). Overwrite those changes?</source>
        <translation>%1 cambió en disco desde que se abrió aquí (otro programa u otra ventana). ¿Sobrescribir esos cambios?</translation>
    </message>
    <message>
        <source>Not saved: %1 changed on disk</source>
        <translation>No guardado: %1 cambió en disco</translation>
    </message>
    <message>
        <source>Cannot save project</source>
        <translation>No se puede guardar el proyecto</translation>
    </message>
    <message>
        <source>%1

The previous file was not changed.</source>
        <translation>%1

El archivo anterior no se modificó.</translation>
    </message>
    <message>
        <source>Save failed: %1</source>
        <translation>Error al guardar: %1</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>Guardado %1</translation>
    </message>
    <message>
        <source>Save Project</source>
        <translation>Guardar proyecto</translation>
    </message>
    <message>
        <source>Revert</source>
        <translation>Volver</translation>
    </message>
    <message>
        <source>Discard all changes since the last save?</source>
        <translation>¿Descartar todos los cambios desde la última vez que se guardó?</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Cambios sin guardar</translation>
    </message>
    <message>
        <source>The project has unsaved changes. Save them?</source>
        <translation>El proyecto tiene cambios sin guardar. ¿Guardarlos?</translation>
    </message>
    <message>
        <source>Autosave failed: %1</source>
        <translation>Error en el guardado automático: %1</translation>
    </message>
    <message>
        <source>Recover</source>
        <translation>Recuperar</translation>
    </message>
    <message>
        <source>Manipulator Studio did not close cleanly last time. Recover the autosaved project?</source>
        <translation>Manipulator Studio no se cerró correctamente la última vez. ¿Recuperar el proyecto guardado automáticamente?</translation>
    </message>
    <message>
        <source>Recovered the autosaved project; save it under a name.</source>
        <translation>Se recuperó el proyecto guardado automáticamente; guárdelo con un nombre.</translation>
    </message>
    <message>
        <source>Recovered the autosaved changes of %1; save to keep them.</source>
        <translation>Se recuperaron los cambios autoguardados de %1; guarde para conservarlos.</translation>
    </message>
</context>
<context>
    <name>ms::ui::IndexWeightsModel</name>
    <message>
        <source>lower ↓</source>
        <translation>menor ↓</translation>
    </message>
    <message>
        <source>higher ↑</source>
        <translation>mayor ↑</translation>
    </message>
    <message>
        <source>%1, weight: &apos;%2&apos; is not a number &gt;= 0</source>
        <translation>%1, peso: «%2» no es un número &gt;= 0</translation>
    </message>
    <message>
        <source>Index</source>
        <translation>Índice</translation>
    </message>
    <message>
        <source>Use</source>
        <translation>Usar</translation>
    </message>
    <message>
        <source>Weight</source>
        <translation>Peso</translation>
    </message>
    <message>
        <source>Better</source>
        <translation>Mejor</translation>
    </message>
</context>
<context>
    <name>ms::ui::JointTableModel</name>
    <message>
        <source>A joint needs a name.</source>
        <translation>Una articulación necesita un nombre.</translation>
    </message>
    <message>
        <source>Rename joint %1</source>
        <translation>Renombrar la articulación %1</translation>
    </message>
    <message>
        <source>The joint type must be revolute or prismatic.</source>
        <translation>El tipo de articulación debe ser rotacional o prismática.</translation>
    </message>
    <message>
        <source>Make joint %1 %2</source>
        <translation>Hacer %2 la articulación %1</translation>
    </message>
    <message>
        <source>prismatic</source>
        <translation>prismática</translation>
    </message>
    <message>
        <source>revolute</source>
        <translation>rotacional</translation>
    </message>
    <message>
        <source>This cell needs a number.</source>
        <translation>Esta celda necesita un número.</translation>
    </message>
    <message>
        <source>Edit %1 of joint %2</source>
        <translation>Editar %1 de la articulación %2</translation>
    </message>
    <message>
        <source>Flip joint %1</source>
        <translation>Invertir la articulación %1</translation>
    </message>
    <message>
        <source>Edit lower limit of joint %1</source>
        <translation>Editar el límite inferior de la articulación %1</translation>
    </message>
    <message>
        <source>Edit upper limit of joint %1</source>
        <translation>Editar el límite superior de la articulación %1</translation>
    </message>
    <message>
        <source>This column cannot be edited.</source>
        <translation>Esta columna no se puede editar.</translation>
    </message>
    <message>
        <source>A robot can have at most %1 joints.</source>
        <translation>Un robot puede tener como máximo %1 articulaciones.</translation>
    </message>
    <message>
        <source>Add joint</source>
        <translation>Añadir articulación</translation>
    </message>
    <message>
        <source>A robot needs at least one joint.</source>
        <translation>Un robot necesita al menos una articulación.</translation>
    </message>
    <message>
        <source>Remove joint %1</source>
        <translation>Eliminar la articulación %1</translation>
    </message>
    <message>
        <source>Move joint %1</source>
        <translation>Mover la articulación %1</translation>
    </message>
    <message>
        <source>Edit the largest speed of joint %1</source>
        <translation>Editar la velocidad máxima de la articulación %1</translation>
    </message>
    <message>
        <source>Edit the largest effort of joint %1</source>
        <translation>Editar el esfuerzo máximo de la articulación %1</translation>
    </message>
</context>
<context>
    <name>ms::ui::LinkTableModel</name>
    <message>
        <source>This cell needs a number.</source>
        <translation>Esta celda necesita un número.</translation>
    </message>
    <message>
        <source>Edit %1 of link %2</source>
        <translation>Editar %1 del eslabón %2</translation>
    </message>
</context>
<context>
    <name>ms::ui::MainWindow</name>
    <message>
        <source>Not changed: %1</source>
        <translation>Sin cambios: %1</translation>
    </message>
    <message>
        <source>Edit refused: %1</source>
        <translation>Edición rechazada: %1</translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation>&amp;Nuevo</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>&amp;Abrir…</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Guardar</translation>
    </message>
    <message>
        <source>Save &amp;As…</source>
        <translation>Guardar &amp;como…</translation>
    </message>
    <message>
        <source>&amp;Revert to Saved</source>
        <translation>&amp;Volver a lo guardado</translation>
    </message>
    <message>
        <source>Export 3D View as &amp;PNG…</source>
        <translation>Exportar la vista 3D como &amp;PNG…</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Salir</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Deshacer</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Rehacer</translation>
    </message>
    <message>
        <source>Angles in &amp;Degrees</source>
        <translation>Ángulos en &amp;grados</translation>
    </message>
    <message>
        <source>Lengths in &amp;Millimetres</source>
        <translation>Longitudes en &amp;milímetros</translation>
    </message>
    <message>
        <source>&amp;Remove Robot</source>
        <translation>&amp;Eliminar robot</translation>
    </message>
    <message>
        <source>&amp;Duplicate Robot</source>
        <translation>&amp;Duplicar robot</translation>
    </message>
    <message>
        <source>Remove robot %1</source>
        <translation>Eliminar el robot %1</translation>
    </message>
    <message>
        <source>Duplicate robot %1</source>
        <translation>Duplicar el robot %1</translation>
    </message>
    <message>
        <source>DH &amp;Frames</source>
        <translation>&amp;Sistemas DH</translation>
    </message>
    <message>
        <source>Manipulability &amp;Ellipsoid</source>
        <translation>&amp;Elipsoide de manipulabilidad</translation>
    </message>
    <message>
        <source>Reset &amp;Camera</source>
        <translation>Restablecer la &amp;cámara</translation>
    </message>
    <message>
        <source>Restore Default &amp;Layout</source>
        <translation>Restaurar la &amp;disposición</translation>
    </message>
    <message>
        <source>&amp;Animate Through Waypoints</source>
        <translation>&amp;Animar por los puntos de paso</translation>
    </message>
    <message>
        <source>&amp;System Language</source>
        <translation>Idioma del &amp;sistema</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Archivo</translation>
    </message>
    <message>
        <source>Open &amp;Recent</source>
        <translation>Abrir &amp;reciente</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Editar</translation>
    </message>
    <message>
        <source>&amp;Robot</source>
        <translation>&amp;Robot</translation>
    </message>
    <message>
        <source>Add &amp;Preset</source>
        <translation>Añadir &amp;predefinido</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ver</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Idioma</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>Ay&amp;uda</translation>
    </message>
    <message>
        <source>&amp;About Manipulator Studio</source>
        <translation>&amp;Acerca de Manipulator Studio</translation>
    </message>
    <message>
        <source>About Manipulator Studio</source>
        <translation>Acerca de Manipulator Studio</translation>
    </message>
    <message>
        <source>&lt;b&gt;Manipulator Studio&lt;/b&gt; %1&lt;br&gt;Design serial robot manipulators for a task: DH model, kinematics, Newton-Euler dynamics, six performance indices.</source>
        <translation>&lt;b&gt;Manipulator Studio&lt;/b&gt; %1&lt;br&gt;Diseño de robots manipuladores seriales para una tarea: modelo DH, cinemática, dinámica de Newton-Euler, seis índices de desempeño.</translation>
    </message>
    <message>
        <source>Main</source>
        <translation>Principal</translation>
    </message>
    <message>
        <source>Add</source>
        <translation>Añadir</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>Eliminar</translation>
    </message>
    <message>
        <source>Up</source>
        <translation>Subir</translation>
    </message>
    <message>
        <source>Down</source>
        <translation>Bajar</translation>
    </message>
    <message>
        <source>Robot (DH table)</source>
        <translation>Robot (tabla DH)</translation>
    </message>
    <message>
        <source>Dynamics (links)</source>
        <translation>Dinámica (eslabones)</translation>
    </message>
    <message>
        <source>Import CSV…</source>
        <translation>Importar CSV…</translation>
    </message>
    <message>
        <source>Export CSV…</source>
        <translation>Exportar CSV…</translation>
    </message>
    <message>
        <source>Task (waypoints)</source>
        <translation>Tarea (puntos de paso)</translation>
    </message>
    <message>
        <source>Analysis</source>
        <translation>Análisis</translation>
    </message>
    <message>
        <source>Log</source>
        <translation>Registro</translation>
    </message>
    <message>
        <source>Untitled</source>
        <translation>Sin título</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>Idioma</translation>
    </message>
    <message>
        <source>The language changes when Manipulator Studio starts again.</source>
        <translation>El idioma cambia al volver a iniciar Manipulator Studio.</translation>
    </message>
    <message>
        <source>Export 3D View</source>
        <translation>Exportar la vista 3D</translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation>Imágenes PNG (*.png)</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Exportar</translation>
    </message>
    <message>
        <source>Cannot write %1</source>
        <translation>No se puede escribir %1</translation>
    </message>
    <message>
        <source>Import Waypoints</source>
        <translation>Importar puntos de paso</translation>
    </message>
    <message>
        <source>CSV files (*.csv)</source>
        <translation>Archivos CSV (*.csv)</translation>
    </message>
    <message>
        <source>Import</source>
        <translation>Importar</translation>
    </message>
    <message>
        <source>Cannot read %1</source>
        <translation>No se puede leer %1</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>Import waypoints</source>
        <translation>Importar puntos de paso</translation>
    </message>
    <message>
        <source>Export Waypoints</source>
        <translation>Exportar puntos de paso</translation>
    </message>
    <message>
        <source>Add preset %1</source>
        <translation>Añadir el predefinido %1</translation>
    </message>
    <message>
        <source>&amp;Import URDF…</source>
        <translation>&amp;Importar URDF…</translation>
    </message>
    <message>
        <source>E&amp;xport Robot as URDF…</source>
        <translation>E&amp;xportar el robot como URDF…</translation>
    </message>
    <message>
        <source>&amp;Symbolic Model…</source>
        <translation>Modelo &amp;simbólico…</translation>
    </message>
    <message>
        <source>Import URDF</source>
        <translation>Importar URDF</translation>
    </message>
    <message>
        <source>URDF files (*.urdf *.xml)</source>
        <translation>Archivos URDF (*.urdf *.xml)</translation>
    </message>
    <message>
        <source>Export URDF</source>
        <translation>Exportar URDF</translation>
    </message>
    <message>
        <source>URDF files (*.urdf)</source>
        <translation>Archivos URDF (*.urdf)</translation>
    </message>
    <message>
        <source>Show the Best &amp;Design over the Robot</source>
        <translation>Mostrar el &amp;mejor diseño sobre el robot</translation>
    </message>
    <message>
        <source>During and after a design run, the best design drawn translucent over the robot</source>
        <translation>Durante y después de una ejecución de diseño, el mejor diseño se dibuja translúcido sobre el robot</translation>
    </message>
    <message>
        <source>Design run in progress</source>
        <translation>Ejecución de diseño en curso</translation>
    </message>
    <message>
        <source>Design run ended</source>
        <translation>Ejecución de diseño finalizada</translation>
    </message>
    <message>
        <source>Optimisation</source>
        <translation>Optimización</translation>
    </message>
    <message>
        <source>Comparison</source>
        <translation>Comparación</translation>
    </message>
    <message>
        <source>Cannot import URDF</source>
        <translation>No se puede importar el URDF</translation>
    </message>
    <message>
        <source>URDF import failed: %1</source>
        <translation>Error al importar el URDF: %1</translation>
    </message>
    <message>
        <source>Cannot export URDF</source>
        <translation>No se puede exportar el URDF</translation>
    </message>
    <message>
        <source>%1

No file was written.</source>
        <translation>%1

No se escribió ningún archivo.</translation>
    </message>
    <message>
        <source>URDF export failed: %1</source>
        <translation>Error al exportar el URDF: %1</translation>
    </message>
    <message>
        <source>Exported the robot &apos;%1&apos; to %2</source>
        <translation>Exportado el robot «%1» a %2</translation>
    </message>
    <message>
        <source>Imported %1 as the robot &apos;%2&apos; (%3 joints, from link &apos;%4&apos; to link &apos;%5&apos;)</source>
        <translation>Se importó %1 como el robot &apos;%2&apos; (%3 articulaciones, del eslabón &apos;%4&apos; al eslabón &apos;%5&apos;)</translation>
    </message>
    <message>
        <source>Note: %1</source>
        <translation>Nota: %1</translation>
    </message>
    <message>
        <source>Comparing %1</source>
        <translation>Comparando %1</translation>
    </message>
    <message>
        <source>&amp;Closed-Form IK Where Possible</source>
        <translation>Cinemática inversa en forma &amp;cerrada si es posible</translation>
    </message>
    <message>
        <source>Solve IK in closed form, every branch, for the arm families that have one; off: always numerically</source>
        <translation>Resolver la cinemática inversa en forma cerrada, todas las ramas, para las familias de brazos que la tienen; desactivado: siempre numéricamente</translation>
    </message>
    <message>
        <source>Workspace</source>
        <translation>Espacio de trabajo</translation>
    </message>
    <message>
        <source>Trajectory</source>
        <translation>Trayectoria</translation>
    </message>
    <message>
        <source>Waypoints</source>
        <translation>Puntos de paso</translation>
    </message>
    <message>
        <source>Path</source>
        <translation>Camino</translation>
    </message>
    <message>
        <source>Drives</source>
        <translation>Accionamientos</translation>
    </message>
    <message>
        <source>Open &amp;Campaign…</source>
        <translation>Abrir &amp;campaña…</translation>
    </message>
    <message>
        <source>A design campaign&apos;s folder or its merged summary: the jobs&apos; states and best designs</source>
        <translation>La carpeta de una campaña de diseño o su resumen combinado: el estado de los trabajos y los mejores diseños</translation>
    </message>
    <message>
        <source>Open a Campaign Folder or a Merged Summary</source>
        <translation>Abrir una carpeta de campaña o un resumen combinado</translation>
    </message>
    <message>
        <source>Cannot open the campaign</source>
        <translation>No se puede abrir la campaña</translation>
    </message>
    <message>
        <source>Cannot open the campaign %1: %2</source>
        <translation>No se puede abrir la campaña %1: %2</translation>
    </message>
    <message numerus="yes">
        <source>Add %n Campaign Design(s)</source>
        <translation>
            <numerusform>Añadir %n diseño de campaña</numerusform>
            <numerusform>Añadir %n diseños de campaña</numerusform>
        </translation>
    </message>
    <message>
        <source>Add Campaign Design</source>
        <translation>Añadir un diseño de campaña</translation>
    </message>
    <message numerus="yes">
        <source>Added %n campaign design(s) to the project and the comparison: %1</source>
        <translation>
            <numerusform>Se añadió %n diseño de campaña al proyecto y a la comparación: %1</numerusform>
            <numerusform>Se añadieron %n diseños de campaña al proyecto y a la comparación: %1</numerusform>
        </translation>
    </message>
    <message>
        <source>Note: %1 were designed for another task than the project&apos;s; the Comparison dock rates them on the project&apos;s task.</source>
        <translation>Nota: %1 se diseñaron para otra tarea distinta de la del proyecto; el panel Comparación los valora sobre la tarea del proyecto.</translation>
    </message>
    <message>
        <source>Opened the campaign %1: %2</source>
        <translation>Abierta la campaña %1: %2</translation>
    </message>
</context>
<context>
    <name>ms::ui::RunHistory</name>
    <message>
        <source>Run</source>
        <translation>Ejecución</translation>
    </message>
    <message>
        <source>Algorithm</source>
        <translation>Algoritmo</translation>
    </message>
    <message>
        <source>Template</source>
        <translation>Plantilla</translation>
    </message>
    <message>
        <source>Generations</source>
        <translation>Generaciones</translation>
    </message>
    <message>
        <source>Best fitness</source>
        <translation>Mejor aptitud</translation>
    </message>
    <message>
        <source>QEP [m²]</source>
        <translation>QEP [m²]</translation>
    </message>
    <message>
        <source>Designed robot</source>
        <translation>Robot diseñado</translation>
    </message>
    <message>
        <source>Tick a run to draw its best fitness in the convergence plot over the shown run&apos;s</source>
        <translation>Marque una ejecución para dibujar su mejor aptitud en la gráfica de convergencia sobre la de la ejecución mostrada</translation>
    </message>
    <message>
        <source>Compare</source>
        <translation>Comparar</translation>
    </message>
    <message>
        <source>Compare the selected runs&apos; designed robots and their templates in the Comparison dock</source>
        <translation>Comparar los robots diseñados de las ejecuciones seleccionadas y sus plantillas en el panel Comparación</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Eliminar</translation>
    </message>
    <message>
        <source>Remove the selected runs from the project (their robots stay)</source>
        <translation>Quitar del proyecto las ejecuciones seleccionadas (sus robots se quedan)</translation>
    </message>
    <message>
        <source> (stopped)</source>
        <translation> (detenida)</translation>
    </message>
    <message>
        <source>not run</source>
        <translation>sin ejecutar</translation>
    </message>
    <message>
        <source>Run %1: tick to overlay its convergence</source>
        <translation>Ejecución %1: márquela para superponer su convergencia</translation>
    </message>
</context>
<context>
    <name>ms::ui::StructureTab</name>
    <message>
        <source>Choose the structure</source>
        <translation>Elegir la estructura</translation>
    </message>
    <message>
        <source>The search chooses the number of joints, each joint&apos;s type and twist, and whether a free length is exactly 0 (EvoNorm or NSGA-II); the template needs the most joints</source>
        <translation>La búsqueda elige el número de articulaciones, el tipo y la torsión de cada una, y si una longitud libre es exactamente 0 (EvoNorm o NSGA-II); la plantilla necesita el máximo de articulaciones</translation>
    </message>
    <message>
        <source>joints </source>
        <translation>articulaciones </translation>
    </message>
    <message>
        <source>to </source>
        <translation>a </translation>
    </message>
    <message>
        <source>revolute or prismatic</source>
        <translation>rotacional o prismática</translation>
    </message>
    <message>
        <source>Each joint&apos;s type is chosen too</source>
        <translation>También se elige el tipo de cada articulación</translation>
    </message>
    <message>
        <source>The twists a joint may take, in degrees, comma separated; &quot;free&quot; lets the twist be any value the design space allows</source>
        <translation>Las torsiones que puede tomar una articulación, en grados, separadas por comas; «free» deja la torsión en cualquier valor que permita el espacio de diseño</translation>
    </message>
    <message>
        <source>reach </source>
        <translation>alcance </translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>A generic arm&apos;s reach; also the stroke of a joint made prismatic</source>
        <translation>El alcance de un brazo genérico; también la carrera de una articulación que pasa a ser prismática</translation>
    </message>
    <message>
        <source>New Generic Arm</source>
        <translation>Nuevo brazo genérico</translation>
    </message>
    <message>
        <source>Add a template of the most joints, all revolute, and free its lengths and masses</source>
        <translation>Añadir una plantilla con el máximo de articulaciones, todas rotacionales, y liberar sus longitudes y masas</translation>
    </message>
    <message>
        <source>The number of joints as a term of the weighted fitness or an objective of NSGA-II</source>
        <translation>El número de articulaciones como término de la aptitud ponderada o como objetivo de NSGA-II</translation>
    </message>
    <message>
        <source>A design whose IK for the task is not closed form scores 1 more (weighted fitness) or is dominated (NSGA-II)</source>
        <translation>Un diseño cuya CI para la tarea no es en forma cerrada suma 1 (aptitud ponderada) o queda dominado (NSGA-II)</translation>
    </message>
    <message>
        <source>Twists [°]:</source>
        <translation>Torsiones [°]:</translation>
    </message>
    <message>
        <source>Structure</source>
        <translation>Estructura</translation>
    </message>
    <message>
        <source>Joints</source>
        <translation>Articulaciones</translation>
    </message>
    <message>
        <source>IK</source>
        <translation>CI</translation>
    </message>
    <message>
        <source>Designs</source>
        <translation>Diseños</translation>
    </message>
    <message>
        <source>Fitness</source>
        <translation>Aptitud</translation>
    </message>
    <message>
        <source>Reached</source>
        <translation>Alcanzados</translation>
    </message>
    <message>
        <source>Add to Project</source>
        <translation>Añadir al proyecto</translation>
    </message>
    <message>
        <source>Add the selected structure&apos;s best design as a robot</source>
        <translation>Añadir como robot el mejor diseño de la estructura seleccionada</translation>
    </message>
    <message>
        <source>Export Table…</source>
        <translation>Exportar tabla…</translation>
    </message>
    <message>
        <source>Choose a template robot first.</source>
        <translation>Elija primero un robot plantilla.</translation>
    </message>
    <message>
        <source>structure: the fewest joints (%1) exceed the most (%2)</source>
        <translation>estructura: el mínimo de articulaciones (%1) supera el máximo (%2)</translation>
    </message>
    <message>
        <source>structure: the template &apos;%1&apos; has %2 joints, fewer than the %3 asked; New Generic Arm makes a template with %3</source>
        <translation>estructura: la plantilla «%1» tiene %2 articulaciones, menos que las %3 pedidas; «Nuevo brazo genérico» crea una plantilla con %3</translation>
    </message>
    <message>
        <source>structure: the twist &apos;%1&apos; is not a number of degrees or &quot;free&quot;</source>
        <translation>estructura: la torsión «%1» no es un número de grados ni «free»</translation>
    </message>
    <message>
        <source>numeric</source>
        <translation>numérica</translation>
    </message>
    <message>
        <source>structure: a twist is listed twice; each twist is one option</source>
        <translation>estructura: un giro aparece dos veces; cada giro es una opción</translation>
    </message>
</context>
<context>
    <name>ms::ui::SymbolicDialog</name>
    <message>
        <source>Keep DH lengths and masses as symbols</source>
        <translation>Mantener las longitudes DH y las masas como símbolos</translation>
    </message>
    <message>
        <source>Generate</source>
        <translation>Generar</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancelar</translation>
    </message>
    <message>
        <source>Export…</source>
        <translation>Exportar…</translation>
    </message>
    <message>
        <source>Symbolic Model of %1</source>
        <translation>Modelo simbólico de %1</translation>
    </message>
    <message>
        <source>Forward kinematics: T, p, roll-pitch-yaw</source>
        <translation>Cinemática directa: T, p, alabeo-cabeceo-guiñada</translation>
    </message>
    <message>
        <source>Geometric Jacobian J</source>
        <translation>Jacobiana geométrica J</translation>
    </message>
    <message>
        <source>Mass matrix M(q)</source>
        <translation>Matriz de masas M(q)</translation>
    </message>
    <message>
        <source>Gravity torques G(q)</source>
        <translation>Pares de gravedad G(q)</translation>
    </message>
    <message>
        <source>Torques tau(q, qd, qdd), Newton-Euler</source>
        <translation>Pares tau(q, qd, qdd), Newton-Euler</translation>
    </message>
    <message>
        <source>LaTeX</source>
        <translation>LaTeX</translation>
    </message>
    <message>
        <source>C function</source>
        <translation>Función en C</translation>
    </message>
    <message>
        <source>Text</source>
        <translation>Texto</translation>
    </message>
    <message>
        <source>Choose what to generate and press Generate.</source>
        <translation>Elija qué generar y pulse Generar.</translation>
    </message>
    <message>
        <source>Export Symbolic Model</source>
        <translation>Exportar modelo simbólico</translation>
    </message>
    <message>
        <source>Generating %1…</source>
        <translation>Generando %1…</translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation>Cancelado.</translation>
    </message>
    <message>
        <source>Cannot generate: %1</source>
        <translation>No se puede generar: %1</translation>
    </message>
    <message>
        <source>Generated in %1 s; %2 terms after simplification.</source>
        <translation>Generado en %1 s; %2 términos tras la simplificación.</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>No se puede escribir %1: %2</translation>
    </message>
</context>
<context>
    <name>ms::ui::TrajectoryPanel</name>
    <message>
        <source>Kind</source>
        <translation>Tipo</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>Velocidad</translation>
    </message>
    <message>
        <source>Accel.</source>
        <translation>Acel.</translation>
    </message>
    <message>
        <source>Time [s]</source>
        <translation>Tiempo [s]</translation>
    </message>
    <message>
        <source>Quintic</source>
        <translation>Quíntica</translation>
    </message>
    <message>
        <source>Via x [m]</source>
        <translation>Paso x [m]</translation>
    </message>
    <message>
        <source>Via y [m]</source>
        <translation>Paso y [m]</translation>
    </message>
    <message>
        <source>Via z [m]</source>
        <translation>Paso z [m]</translation>
    </message>
    <message>
        <source>Peak speed: m/s along the path for LIN and CIRC, rad/s (or m/s) of every joint for PTP</source>
        <translation>Velocidad máxima: m/s a lo largo del camino para LIN y CIRC, rad/s (o m/s) de cada articulación para PTP</translation>
    </message>
    <message>
        <source>Peak acceleration: m/s² along the path for LIN and CIRC, rad/s² of every joint for PTP</source>
        <translation>Aceleración máxima: m/s² a lo largo del camino para LIN y CIRC, rad/s² de cada articulación para PTP</translation>
    </message>
    <message>
        <source>A fixed duration (0: from the speed and acceleration)</source>
        <translation>Una duración fija (0: a partir de la velocidad y la aceleración)</translation>
    </message>
    <message>
        <source> kg</source>
        <translation> kg</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <source>Add Path</source>
        <translation>Añadir camino</translation>
    </message>
    <message>
        <source>One LIN segment per pair of waypoints, at 0.25 m/s</source>
        <translation>Un segmento LIN por cada par de puntos de paso, a 0,25 m/s</translation>
    </message>
    <message>
        <source>Remove Path</source>
        <translation>Quitar el camino</translation>
    </message>
    <message>
        <source>Path</source>
        <translation>Camino</translation>
    </message>
    <message>
        <source>Payload:</source>
        <translation>Carga útil:</translation>
    </message>
    <message>
        <source>COM (tool frame):</source>
        <translation>CM (marco de la herramienta):</translation>
    </message>
    <message>
        <source>Time step:</source>
        <translation>Paso de tiempo:</translation>
    </message>
    <message>
        <source>Joint positions q</source>
        <translation>Posiciones articulares q</translation>
    </message>
    <message>
        <source>Joint speeds qd</source>
        <translation>Velocidades articulares qd</translation>
    </message>
    <message>
        <source>Joint torques τ</source>
        <translation>Pares articulares τ</translation>
    </message>
    <message>
        <source>Play</source>
        <translation>Reproducir</translation>
    </message>
    <message>
        <source>No plan yet.</source>
        <translation>Aún no hay plan.</translation>
    </message>
    <message>
        <source>A path needs at least two waypoints.</source>
        <translation>Un camino necesita al menos dos puntos de paso.</translation>
    </message>
    <message>
        <source>Add a path</source>
        <translation>Añadir un camino</translation>
    </message>
    <message>
        <source>Remove the path</source>
        <translation>Quitar el camino</translation>
    </message>
    <message>
        <source>%1 → %2</source>
        <translation>%1 → %2</translation>
    </message>
    <message>
        <source>Segment %1: %2 must be a number, not &quot;%3&quot;.</source>
        <translation>Segmento %1: %2 debe ser un número, no «%3».</translation>
    </message>
    <message>
        <source>the speed</source>
        <translation>la velocidad</translation>
    </message>
    <message>
        <source>the acceleration</source>
        <translation>la aceleración</translation>
    </message>
    <message>
        <source>the duration</source>
        <translation>la duración</translation>
    </message>
    <message>
        <source>the via point</source>
        <translation>el punto de paso del arco</translation>
    </message>
    <message>
        <source>Edit the path</source>
        <translation>Editar el camino</translation>
    </message>
    <message>
        <source>The task has no path. Add Path makes one LIN segment per pair of waypoints.</source>
        <translation>La tarea no tiene camino. Añadir camino crea un segmento LIN por cada par de puntos de paso.</translation>
    </message>
    <message>
        <source>The project has no robot.</source>
        <translation>El proyecto no tiene robot.</translation>
    </message>
    <message>
        <source>Planning…</source>
        <translation>Planificando…</translation>
    </message>
    <message>
        <source>Cannot plan the path: %1</source>
        <translation>No se puede planificar el camino: %1</translation>
    </message>
    <message>
        <source>%1 s, %2 samples. </source>
        <translation>%1 s, %2 muestras. </translation>
    </message>
    <message>
        <source>Feasible: no branch jump, unreachable stretch, singularity or limit.</source>
        <translation>Factible: sin saltos de rama, tramos inalcanzables, singularidades ni límites.</translation>
    </message>
    <message numerus="yes">
        <source>Infeasible: %n event(s).</source>
        <translation>
            <numerusform>No factible: %n evento.</numerusform>
            <numerusform>No factible: %n eventos.</numerusform>
        </translation>
    </message>
    <message>
        <source>Worst margin %1 % (%2 of joint %3 at %4 s).</source>
        <translation>Peor margen %1 % (%2 de la articulación %3 a los %4 s).</translation>
    </message>
    <message>
        <source>effort</source>
        <translation>esfuerzo</translation>
    </message>
    <message>
        <source>speed</source>
        <translation>velocidad</translation>
    </message>
    <message>
        <source>%1 s, segment %2: %3</source>
        <translation>%1 s, segmento %2: %3</translation>
    </message>
    <message>
        <source>t = %1 s</source>
        <translation>t = %1 s</translation>
    </message>
    <message>
        <source>t [s]</source>
        <translation>t [s]</translation>
    </message>
    <message>
        <source>joint %1</source>
        <translation>articulación %1</translation>
    </message>
    <message>
        <source>beyond the limit</source>
        <translation>más allá del límite</translation>
    </message>
    <message>
        <source>q [rad | m]</source>
        <translation>q [rad | m]</translation>
    </message>
    <message>
        <source>qd [rad/s | m/s]</source>
        <translation>qd [rad/s | m/s]</translation>
    </message>
    <message>
        <source>τ [N m | N]</source>
        <translation>τ [N m | N]</translation>
    </message>
    <message>
        <source>the tool cannot reach the path</source>
        <translation>la herramienta no puede alcanzar el camino</translation>
    </message>
    <message>
        <source>the joint limits keep the tool from the path</source>
        <translation>los límites articulares impiden a la herramienta seguir el camino</translation>
    </message>
    <message>
        <source>joint %1 moves %2 in one time step: the IK changed branch or the path crosses a singularity</source>
        <translation>la articulación %1 se mueve %2 en un paso de tiempo: la cinemática inversa cambió de rama o el camino cruza una singularidad</translation>
    </message>
    <message>
        <source>1/CN falls to %1: the arm is at a singularity</source>
        <translation>1/CN cae a %1: el brazo está en una singularidad</translation>
    </message>
    <message>
        <source>det J changes sign: the path crosses a singularity</source>
        <translation>det J cambia de signo: el camino cruza una singularidad</translation>
    </message>
    <message>
        <source>joint %1 moves faster than its velocity limit (%2 &gt; %3)</source>
        <translation>la articulación %1 se mueve más rápido que su límite de velocidad (%2 &gt; %3)</translation>
    </message>
    <message>
        <source>joint %1 needs more than its effort limit (%2 &gt; %3)</source>
        <translation>la articulación %1 necesita más que su límite de esfuerzo (%2 &gt; %3)</translation>
    </message>
    <message>
        <source>Blend [m]</source>
        <translation>Transición [m]</translation>
    </message>
    <message>
        <source>LIN into LIN: the tool leaves the line this far before the segment&apos;s end and turns on the arc tangent to both lines, without stopping (0: it stops at the waypoint)</source>
        <translation>De LIN a LIN: la herramienta deja la recta a esta distancia antes del final del segmento y gira por el arco tangente a ambas rectas, sin detenerse (0: se detiene en el punto de paso)</translation>
    </message>
    <message>
        <source>the blend</source>
        <translation>la transición</translation>
    </message>
    <message>
        <source>Double-click to choose PTP, LIN or CIRC</source>
        <translation>Doble clic para elegir PTP, LIN o CIRC</translation>
    </message>
</context>
<context>
    <name>ms::ui::UrdfImportDialog</name>
    <message>
        <source>Import URDF: %1</source>
        <translation>Importar URDF: %1</translation>
    </message>
    <message>
        <source>Link</source>
        <translation>Eslabón</translation>
    </message>
    <message>
        <source>Joint from parent</source>
        <translation>Articulación desde el padre</translation>
    </message>
    <message>
        <source>Type</source>
        <translation>Tipo</translation>
    </message>
    <message>
        <source>Mass [kg]</source>
        <translation>Masa [kg]</translation>
    </message>
    <message>
        <source> (mimic)</source>
        <translation> (mimic)</translation>
    </message>
    <message>
        <source>none</source>
        <translation>ninguna</translation>
    </message>
    <message>
        <source>Import</source>
        <translation>Importar</translation>
    </message>
    <message>
        <source>Root link:</source>
        <translation>Eslabón raíz:</translation>
    </message>
    <message>
        <source>Tip link (tool frame):</source>
        <translation>Eslabón final (marco de la herramienta):</translation>
    </message>
    <message>
        <source>Choose the chain to import; clicking a link makes it the tip.</source>
        <translation>Elija la cadena que desea importar; al pulsar un eslabón, este pasa a ser el final.</translation>
    </message>
    <message numerus="yes">
        <source>%n joint(s) (%1) from &apos;%2&apos; to &apos;%3&apos;.</source>
        <translation>
            <numerusform>%n articulación (%1) de &apos;%2&apos; a &apos;%3&apos;.</numerusform>
            <numerusform>%n articulaciones (%1) de &apos;%2&apos; a &apos;%3&apos;.</numerusform>
        </translation>
    </message>
    <message>
        <source>Carry moving side branches (fingers) as fixed bodies, held at:</source>
        <translation>Llevar las ramas laterales móviles (dedos) como cuerpos fijos, sujetas en:</translation>
    </message>
    <message>
        <source>Joint</source>
        <translation>Articulación</translation>
    </message>
    <message>
        <source>Position [rad | m]</source>
        <translation>Posición [rad | m]</translation>
    </message>
</context>
<context>
    <name>ms::ui::WaypointTableModel</name>
    <message>
        <source>A waypoint needs a position.</source>
        <translation>Un punto de paso necesita una posición.</translation>
    </message>
    <message>
        <source>&quot;%1&quot; is not one of x, y, z, roll, pitch, yaw.</source>
        <translation>«%1» no es ninguno de x, y, z, roll, pitch, yaw.</translation>
    </message>
    <message>
        <source>A tolerance is needed.</source>
        <translation>Se necesita una tolerancia.</translation>
    </message>
    <message>
        <source>Edit waypoint %1</source>
        <translation>Editar el punto de paso %1</translation>
    </message>
    <message>
        <source>Add waypoint</source>
        <translation>Añadir punto de paso</translation>
    </message>
    <message>
        <source>Remove waypoint %1</source>
        <translation>Eliminar el punto de paso %1</translation>
    </message>
    <message>
        <source>Move waypoint %1</source>
        <translation>Mover el punto de paso %1</translation>
    </message>
</context>
<context>
    <name>ms::ui::WorkspacePanel</name>
    <message>
        <source>Joint-space samples in all, over the replicas</source>
        <translation>Muestras del espacio articular en total, entre todas las réplicas</translation>
    </message>
    <message>
        <source>Randomised replicas of the Sobol sequence: their spread gives the 95 % intervals</source>
        <translation>Réplicas aleatorizadas de la secuencia de Sobol: su dispersión da los intervalos del 95 %</translation>
    </message>
    <message>
        <source>Position (x, y, z)</source>
        <translation>Posición (x, y, z)</translation>
    </message>
    <message>
        <source>Full pose</source>
        <translation>Pose completa</translation>
    </message>
    <message>
        <source>Planar (x, y)</source>
        <translation>Plano (x, y)</translation>
    </message>
    <message>
        <source>Planar with yaw (x, y, yaw)</source>
        <translation>Plano con guiñada (x, y, guiñada)</translation>
    </message>
    <message>
        <source>The Jacobian rows of the indices, as for the task analysis</source>
        <translation>Las filas de la jacobiana para los índices, como en el análisis de la tarea</translation>
    </message>
    <message>
        <source>Whole workspace</source>
        <translation>Todo el espacio de trabajo</translation>
    </message>
    <message>
        <source>Task region (project)</source>
        <translation>Región de la tarea (proyecto)</translation>
    </message>
    <message>
        <source>Around the waypoints (+10 %)</source>
        <translation>Alrededor de los puntos de paso (+10 %)</translation>
    </message>
    <message>
        <source>Custom</source>
        <translation>Personalizada</translation>
    </message>
    <message>
        <source>A box by its corners or a sphere by its centre and radius, in metres</source>
        <translation>Una caja por sus esquinas o una esfera por su centro y radio, en metros</translation>
    </message>
    <message>
        <source>Store as Task Region</source>
        <translation>Guardar como región de la tarea</translation>
    </message>
    <message>
        <source>Keep the chosen region in the project&apos;s task (undoable): the CLI and design runs use it too</source>
        <translation>Guardar la región elegida en la tarea del proyecto (se puede deshacer): la CLI y las ejecuciones de diseño también la usan</translation>
    </message>
    <message>
        <source>Remove Task Region</source>
        <translation>Quitar la región de la tarea</translation>
    </message>
    <message>
        <source>Start</source>
        <translation>Iniciar</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Detener</translation>
    </message>
    <message>
        <source>Sampling</source>
        <translation>Muestreo</translation>
    </message>
    <message>
        <source>Samples:</source>
        <translation>Muestras:</translation>
    </message>
    <message>
        <source>Replicas:</source>
        <translation>Réplicas:</translation>
    </message>
    <message>
        <source>Seed:</source>
        <translation>Semilla:</translation>
    </message>
    <message>
        <source>Rows:</source>
        <translation>Filas:</translation>
    </message>
    <message>
        <source>Region:</source>
        <translation>Región:</translation>
    </message>
    <message>
        <source>Start samples the robot&apos;s joint space.</source>
        <translation>Iniciar muestrea el espacio articular del robot.</translation>
    </message>
    <message>
        <source>Mean (95 %)</source>
        <translation>Media (95 %)</translation>
    </message>
    <message>
        <source>Min</source>
        <translation>Mín.</translation>
    </message>
    <message>
        <source>Median</source>
        <translation>Mediana</translation>
    </message>
    <message>
        <source>Max</source>
        <translation>Máx.</translation>
    </message>
    <message>
        <source>GCI (joint space)</source>
        <translation>GCI (espacio articular)</translation>
    </message>
    <message>
        <source>GCI (volume)</source>
        <translation>GCI (volumen)</translation>
    </message>
    <message>
        <source>Reachable</source>
        <translation>Alcanzable</translation>
    </message>
    <message>
        <source>Show in the 3D view</source>
        <translation>Mostrar en la vista 3D</translation>
    </message>
    <message>
        <source>Log scale</source>
        <translation>Escala logarítmica</translation>
    </message>
    <message>
        <source>None</source>
        <translation>Ninguna</translation>
    </message>
    <message>
        <source>Export Cloud…</source>
        <translation>Exportar nube…</translation>
    </message>
    <message>
        <source>Export Table…</source>
        <translation>Exportar tabla…</translation>
    </message>
    <message>
        <source>Display</source>
        <translation>Visualización</translation>
    </message>
    <message>
        <source>Colour by:</source>
        <translation>Colorear por:</translation>
    </message>
    <message>
        <source>Section:</source>
        <translation>Sección:</translation>
    </message>
    <message>
        <source>Export Workspace Cloud</source>
        <translation>Exportar la nube del espacio de trabajo</translation>
    </message>
    <message>
        <source>CSV (*.csv);;VTK PolyData (*.vtp)</source>
        <translation>CSV (*.csv);;VTK PolyData (*.vtp)</translation>
    </message>
    <message>
        <source>Export Workspace Table</source>
        <translation>Exportar la tabla del espacio de trabajo</translation>
    </message>
    <message>
        <source>Cannot sample the workspace: %1</source>
        <translation>No se puede muestrear el espacio de trabajo: %1</translation>
    </message>
    <message>
        <source>Workspace: %1 samples analysed</source>
        <translation>Espacio de trabajo: %1 muestras analizadas</translation>
    </message>
    <message>
        <source>Workspace: stopped after %1 samples</source>
        <translation>Espacio de trabajo: detenido tras %1 muestras</translation>
    </message>
    <message>
        <source>The project&apos;s task region: %1</source>
        <translation>La región de la tarea del proyecto: %1</translation>
    </message>
    <message>
        <source>Set the task region</source>
        <translation>Fijar la región de la tarea</translation>
    </message>
    <message>
        <source>Task region: %1</source>
        <translation>Región de la tarea: %1</translation>
    </message>
    <message>
        <source>Task Region</source>
        <translation>Región de la tarea</translation>
    </message>
    <message>
        <source>Remove the task region</source>
        <translation>Quitar la región de la tarea</translation>
    </message>
    <message>
        <source>Sampling %1 configurations…</source>
        <translation>Muestreando %1 configuraciones…</translation>
    </message>
    <message>
        <source>The mean of the interior and the occupied cells; min and max are those two at the resolution %1 m</source>
        <translation>La media de las celdas interiores y las ocupadas; mín. y máx. son esas dos a la resolución de %1 m</translation>
    </message>
    <message>
        <source>%1 samples (%2 in the region), %3 replicas; the arm is planar: reachable area at a resolution of %4 m, between %5 and %6 %7.</source>
        <translation>%1 muestras (%2 en la región), %3 réplicas; el brazo es plano: área alcanzable a una resolución de %4 m, entre %5 y %6 %7.</translation>
    </message>
    <message>
        <source>%1 samples (%2 in the region), %3 replicas; reachable volume at a resolution of %4 m, between %5 and %6 %7.</source>
        <translation>%1 muestras (%2 en la región), %3 réplicas; volumen alcanzable a una resolución de %4 m, entre %5 y %6 %7.</translation>
    </message>
    <message>
        <source>Sampling…</source>
        <translation>Muestreando…</translation>
    </message>
    <message>
        <source>Stopped early.</source>
        <translation>Detenido antes de terminar.</translation>
    </message>
    <message>
        <source>More than a fifth of the cells hold one sample: take more samples for this resolution.</source>
        <translation>Más de una quinta parte de las celdas tienen una sola muestra: tome más muestras para esta resolución.</translation>
    </message>
    <message>
        <source>The arm is planar: its workspace is an area, shown whole.</source>
        <translation>El brazo es plano: su espacio de trabajo es un área, que se muestra entera.</translation>
    </message>
    <message>
        <source>%1 = %2 m: section area %3 m²</source>
        <translation>%1 = %2 m: área de la sección %3 m²</translation>
    </message>
</context>
</TS>
