<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:12">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <rhopgradient value="2" comment="Initial density gradient 1:Rhop0, 2:Water column, 3:Max. water height (default=2)" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="5" auto="false" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.05" comment="Initial inter-particle distance" units_comment="metres (m)">
                <pointmin x="-0.5" y="-0.5" z="-0.5" />
                <pointmax x="12.5" y="10.5" z="7.5" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>real | bound</setshapemode>
                    <setmkbound mk="10" />
                    <drawbox>
                        <boxfill>bottom | left | right | front | back</boxfill>
                        <point x="0.0" y="2.0" z="0.0" />
                        <size x="11.0" y="6.0" z="3.0" />
                    </drawbox>
                    <shapeout file="Domain" />
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" />
                    <drawcylinder radius="0.025" mask="1">
                        <point x="5" y="5" z="5.2" />
                        <point x="6" y="5" z="5.2" />
                    </drawcylinder>
                    <setmkbound mk="1" />
                    <drawcylinder radius="0.025" mask="1">
                        <point x="6" y="5" z="5.2" />
                        <point x="7" y="5" z="5.2" />
                    </drawcylinder>
                    <setmkbound mk="2" />
                    <drawcylinder radius="0.025" mask="1">
                        <point x="7" y="5" z="5.2" />
                        <point x="8" y="5" z="5.2" />
                    </drawcylinder>
                    <setmkbound mk="3" />
                    <drawcylinder radius="0.025" mask="1">
                        <point x="8" y="5" z="5.2" />
                        <point x="9" y="5" z="5.2" />
                    </drawcylinder>
                    <shapeout file="Pendulum" />
                    <setmkbound mk="4" />
                    <drawsphere radius="0.35" mask="1">
                        <point x="9.35" y="5" z="5.2" />
                    </drawsphere>
                    <shapeout file="WreckingBall" />
                    <setmkbound mk="51" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="4.70" y="3.70" z="0.05" />
                        <size x="0.5" y="0.5" z="0.5" />
                    </drawbox>
                    <setmkbound mk="52" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="4.70" y="4.25" z="0.05" />
                        <size x="0.5" y="0.5" z="0.5" />
                    </drawbox>
                    <setmkbound mk="53" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="4.70" y="4.8" z="0.05" />
                        <size x="0.5" y="0.5" z="0.5" />
                    </drawbox>
                    <setmkbound mk="54" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="4.70" y="5.35" z="0.05" />
                        <size x="0.5" y="0.5" z="0.5" />
                    </drawbox>
                    <setmkbound mk="55" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="4.70" y="5.9" z="0.05" />
                        <size x="0.5" y="0.5" z="0.5" />
                    </drawbox>
                    <setmkbound mk="56" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="4.70" y="3.45" z="0.6" />
                        <size x="0.5" y="0.5" z="0.5" />
                    </drawbox>
                    <setmkbound mk="57" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="4.70" y="4.0" z="0.6" />
                        <size x="0.5" y="0.5" z="0.5" />
                    </drawbox>
                    <setmkbound mk="58" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="4.70" y="4.55" z="0.6" />
                        <size x="0.5" y="0.5" z="0.5" />
                    </drawbox>
                    <setmkbound mk="59" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="4.70" y="5.1" z="0.6" />
                        <size x="0.5" y="0.5" z="0.5" />
                    </drawbox>
                    <setmkbound mk="60" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="4.70" y="5.65" z="0.6" />
                        <size x="0.5" y="0.5" z="0.5" />
                    </drawbox>
                    <setmkbound mk="61" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="4.70" y="6.2" z="0.6" />
                        <size x="0.5" y="0.5" z="0.5" />
                    </drawbox>
                    <setmkbound mk="62" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="4.70" y="3.70" z="1.15" />
                        <size x="0.5" y="0.5" z="0.5" />
                    </drawbox>
                    <setmkbound mk="63" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="4.70" y="4.25" z="1.15" />
                        <size x="0.5" y="0.5" z="0.5" />
                    </drawbox>
                    <setmkbound mk="64" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="4.70" y="4.8" z="1.15" />
                        <size x="0.5" y="0.5" z="0.5" />
                    </drawbox>
                    <setmkbound mk="65" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="4.70" y="5.35" z="1.15" />
                        <size x="0.5" y="0.5" z="0.5" />
                    </drawbox>
                    <setmkbound mk="66" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="4.70" y="5.9" z="1.15" />
                        <size x="0.5" y="0.5" z="0.5" />
                    </drawbox>
                    <shapeout file="Boxes" />
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="0-3" relativeweight="1.2" property="steel" />
            <floating mkbound="4" relativeweight="2.5" property="steel" />
            <floating mkbound="51-66" relativeweight="1.2" property="soft-wood" />
        </floatings>
        <properties>
            <propertyfile file="Floating_Materials.xml" path="materials" />
            <links>
                <link mkbound="10" property="steel" comment="Property for the fixed bound" />
            </links>
        </properties>
    </casedef>
    <execution>
        <special>
            <chrono>
                <_savedata value="0.02" comment="Saves CSV with data exchange for each time interval (0=all steps)" />
                <schemescale value="1" comment="Scale used to create the initial scheme of Chrono objects (default=1)" />
                <collision activate="true">
                    <distancedp value="0.5" comment="Allowed collision overlap according Dp (default=0.5)" />
                    <contactmethod value="0" comment="Contact method type. 0:NSC (Non Smooth Contacts), 1:SMC (SMooth Contacts). (default=0)" />
                </collision>
                <bodyfixed id="domain" mkbound="10" modelfile="AutoActual" modelnormal="invert" />
                <bodyfloating id="arm" mkbound="0-3" />
                <bodyfloating id="ball" mkbound="4" modelfile="AutoActual" />
                <bodyfloating id="box" mkbound="51-66" modelfile="AutoActual" />
                <link_spheric idbody1="arm0">
                    <rotpoint x="5" y="5" z="5.2" comment="Point for rotation" />
                    <stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0" comment="Torsional damping [Nms/rad]" />
                </link_spheric>
                <link_spheric idbody1="arm0" idbody2="arm1">
                    <rotpoint x="6" y="5" z="5.2" comment="Point for rotation" />
                    <stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0" comment="Torsional damping [Nms/rad]" />
                </link_spheric>
                <link_spheric idbody1="arm1" idbody2="arm2">
                    <rotpoint x="7" y="5" z="5.2" comment="Point for rotation" />
                    <stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0" comment="Torsional damping [Nms/rad]" />
                </link_spheric>
                <link_spheric idbody1="arm2" idbody2="arm3">
                    <rotpoint x="8" y="5" z="5.2" comment="Point for rotation" />
                    <stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0" comment="Torsional damping [Nms/rad]" />
                </link_spheric>
                <link_spheric idbody1="arm3" idbody2="ball">
                    <rotpoint x="9" y="5" z="5.2" comment="Point for rotation" />
                    <stiffness value="0" comment="Torsional stiffness [Nm/rad]" />
                    <damping value="0" comment="Torsional damping [Nms/rad]" />
                </link_spheric>
            </chrono>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.01" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="1" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="0" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="0" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="3" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="3" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.01" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default + 10%" />
            </simulationdomain>
        </parameters>
        <particles np="91319" nb="91319" nbf="67541" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="0" y="2" z="0" />
                    <posmax x="11" y="8" z="5.55" />
                </positions>
                <fixed count="67541" id="0-67540" mkcount="1" mkvalues="20" />
                <floating count="23778" id="67541-91318" mkcount="21" mkvalues="10-14,61-76" />
            </_summary>
            <fixed mkbound="10" mk="20" begin="0" count="67541" property="steel" />
            <floating mkbound="0" mk="10" begin="67541" count="161" property="steel">
                <massbody value="24.15" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="5.47826" y="5" z="5.2" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.09" v12="2.39392e-17" v13="-1.62913e-18" />
                    <values v21="2.39392e-17" v22="2.08109" v23="1.30104e-18" />
                    <values v31="-1.62913e-18" v32="1.30104e-18" v33="2.08109" />
                </inertia>
            </floating>
            <floating mkbound="1" mk="11" begin="67702" count="161" property="steel">
                <massbody value="24.15" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="6.47826" y="5" z="5.2" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.09" v12="2.28983e-17" v13="9.72954e-19" />
                    <values v21="2.28983e-17" v22="2.08109" v23="1.30104e-18" />
                    <values v31="9.72954e-19" v32="1.30104e-18" v33="2.08109" />
                </inertia>
            </floating>
            <floating mkbound="2" mk="12" begin="67863" count="161" property="steel">
                <massbody value="24.15" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="7.47826" y="5" z="5.2" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.09" v12="2.498e-17" v13="9.72954e-19" />
                    <values v21="2.498e-17" v22="2.08109" v23="1.30104e-18" />
                    <values v31="9.72954e-19" v32="1.30104e-18" v33="2.08109" />
                </inertia>
            </floating>
            <floating mkbound="3" mk="13" begin="68024" count="160" property="steel">
                <massbody value="24" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="8.475" y="5" z="5.2" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="0.09" v12="2.08167e-18" v13="-1.04083e-18" />
                    <values v21="2.08167e-18" v22="2.04" v23="-1.30104e-18" />
                    <values v31="-1.04083e-18" v32="-1.30104e-18" v33="2.04" />
                </inertia>
            </floating>
            <floating mkbound="4" mk="14" begin="68184" count="1839" property="steel">
                <massbody value="574.688" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="9.35" y="5" z="5.2" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="33.175" v12="-3.47812e-15" v13="-7.58942e-17" />
                    <values v21="-3.47812e-15" v22="33.175" v23="-3.7405e-17" />
                    <values v31="-7.58942e-17" v32="-3.7405e-17" v33="33.175" />
                </inertia>
            </floating>
            <floating mkbound="51" mk="61" begin="70023" count="1331" property="soft-wood">
                <massbody value="199.65" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="4.95" y="3.95" z="0.3" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="9.9825" v12="-1.21569e-15" v13="4.3715e-17" />
                    <values v21="-1.21569e-15" v22="9.9825" v23="-8.95117e-17" />
                    <values v31="4.3715e-17" v32="-8.95117e-17" v33="9.9825" />
                </inertia>
            </floating>
            <floating mkbound="52" mk="62" begin="71354" count="1331" property="soft-wood">
                <massbody value="199.65" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="4.95" y="4.5" z="0.3" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="9.9825" v12="2.83107e-16" v13="4.3715e-17" />
                    <values v21="2.83107e-16" v22="9.9825" v23="4.78784e-17" />
                    <values v31="4.3715e-17" v32="4.78784e-17" v33="9.9825" />
                </inertia>
            </floating>
            <floating mkbound="53" mk="63" begin="72685" count="1331" property="soft-wood">
                <massbody value="199.65" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="4.95" y="5.05" z="0.3" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="9.9825" v12="7.16094e-16" v13="4.3715e-17" />
                    <values v21="7.16094e-16" v22="9.9825" v23="-9.36751e-17" />
                    <values v31="4.3715e-17" v32="-9.36751e-17" v33="9.9825" />
                </inertia>
            </floating>
            <floating mkbound="54" mk="64" begin="74016" count="1331" property="soft-wood">
                <massbody value="199.65" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="4.95" y="5.6" z="0.3" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="9.9825" v12="-1.16573e-16" v13="4.3715e-17" />
                    <values v21="-1.16573e-16" v22="9.9825" v23="-2.08167e-18" />
                    <values v31="4.3715e-17" v32="-2.08167e-18" v33="9.9825" />
                </inertia>
            </floating>
            <floating mkbound="55" mk="65" begin="75347" count="1331" property="soft-wood">
                <massbody value="199.65" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="4.95" y="6.15" z="0.3" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="9.9825" v12="-8.16014e-16" v13="4.3715e-17" />
                    <values v21="-8.16014e-16" v22="9.9825" v23="8.95117e-17" />
                    <values v31="4.3715e-17" v32="8.95117e-17" v33="9.9825" />
                </inertia>
            </floating>
            <floating mkbound="56" mk="66" begin="76678" count="1331" property="soft-wood">
                <massbody value="199.65" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="4.95" y="3.7" z="0.85" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="9.9825" v12="-4.82947e-16" v13="-7.49401e-17" />
                    <values v21="-4.82947e-16" v22="9.9825" v23="9.78384e-17" />
                    <values v31="-7.49401e-17" v32="9.78384e-17" v33="9.9825" />
                </inertia>
            </floating>
            <floating mkbound="57" mk="67" begin="78009" count="1331" property="soft-wood">
                <massbody value="199.65" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="4.95" y="4.25" z="0.85" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="9.9825" v12="-1.16573e-16" v13="-7.49401e-17" />
                    <values v21="-1.16573e-16" v22="9.9825" v23="-9.15934e-17" />
                    <values v31="-7.49401e-17" v32="-9.15934e-17" v33="9.9825" />
                </inertia>
            </floating>
            <floating mkbound="58" mk="68" begin="79340" count="1331" property="soft-wood">
                <massbody value="199.65" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="4.95" y="4.8" z="0.85" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="9.9825" v12="6.4948e-16" v13="-7.49401e-17" />
                    <values v21="6.4948e-16" v22="9.9825" v23="-9.36751e-17" />
                    <values v31="-7.49401e-17" v32="-9.36751e-17" v33="9.9825" />
                </inertia>
            </floating>
            <floating mkbound="59" mk="69" begin="80671" count="1331" property="soft-wood">
                <massbody value="199.65" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="4.95" y="5.35" z="0.85" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="9.9825" v12="5.4956e-16" v13="-7.49401e-17" />
                    <values v21="5.4956e-16" v22="9.9825" v23="9.05526e-17" />
                    <values v31="-7.49401e-17" v32="9.05526e-17" v33="9.9825" />
                </inertia>
            </floating>
            <floating mkbound="60" mk="70" begin="82002" count="1331" property="soft-wood">
                <massbody value="199.65" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="4.95" y="5.9" z="0.85" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="9.9825" v12="3.16414e-16" v13="-7.49401e-17" />
                    <values v21="3.16414e-16" v22="9.9825" v23="9.78384e-17" />
                    <values v31="-7.49401e-17" v32="9.78384e-17" v33="9.9825" />
                </inertia>
            </floating>
            <floating mkbound="61" mk="71" begin="83333" count="1331" property="soft-wood">
                <massbody value="199.65" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="4.95" y="6.45" z="0.85" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="9.9825" v12="-7.82707e-16" v13="-7.49401e-17" />
                    <values v21="-7.82707e-16" v22="9.9825" v23="1.85268e-16" />
                    <values v31="-7.49401e-17" v32="1.85268e-16" v33="9.9825" />
                </inertia>
            </floating>
            <floating mkbound="62" mk="72" begin="84664" count="1331" property="soft-wood">
                <massbody value="199.65" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="4.95" y="3.95" z="1.4" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="9.9825" v12="-1.21569e-15" v13="-1.66533e-17" />
                    <values v21="-1.21569e-15" v22="9.9825" v23="8.95117e-17" />
                    <values v31="-1.66533e-17" v32="8.95117e-17" v33="9.9825" />
                </inertia>
            </floating>
            <floating mkbound="63" mk="73" begin="85995" count="1331" property="soft-wood">
                <massbody value="199.65" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="4.95" y="4.5" z="1.4" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="9.9825" v12="2.83107e-16" v13="-1.66533e-17" />
                    <values v21="2.83107e-16" v22="9.9825" v23="-5.20417e-18" />
                    <values v31="-1.66533e-17" v32="-5.20417e-18" v33="9.9825" />
                </inertia>
            </floating>
            <floating mkbound="64" mk="74" begin="87326" count="1331" property="soft-wood">
                <massbody value="199.65" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="4.95" y="5.05" z="1.4" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="9.9825" v12="7.16094e-16" v13="-1.66533e-17" />
                    <values v21="7.16094e-16" v22="9.9825" v23="-4.3715e-17" />
                    <values v31="-1.66533e-17" v32="-4.3715e-17" v33="9.9825" />
                </inertia>
            </floating>
            <floating mkbound="65" mk="75" begin="88657" count="1331" property="soft-wood">
                <massbody value="199.65" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="4.95" y="5.6" z="1.4" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="9.9825" v12="-1.16573e-16" v13="-1.66533e-17" />
                    <values v21="-1.16573e-16" v22="9.9825" v23="0" />
                    <values v31="-1.66533e-17" v32="0" v33="9.9825" />
                </inertia>
            </floating>
            <floating mkbound="66" mk="76" begin="89988" count="1331" property="soft-wood">
                <massbody value="199.65" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="4.95" y="6.15" z="1.4" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="9.9825" v12="-8.16014e-16" v13="-1.66533e-17" />
                    <values v21="-8.16014e-16" v22="9.9825" v23="9.15934e-17" />
                    <values v31="-1.66533e-17" v32="9.15934e-17" v33="9.9825" />
                </inertia>
            </floating>
            <properties>
                <links>
                    <link mk="10-14,20" property="steel" />
                    <link mk="61-76" property="soft-wood" />
                </links>
                <property name="soft-wood">
                    <Young_Modulus value="70000000.0" comment="Young Modulus (N/m2)" />
                    <PoissonRatio value="0.10" comment="Poisson Ratio (-)" />
                    <Restitution_Coefficient value="0.50" comment="Restitution Coefficient (-)" />
                    <Kfric value="0.75" comment="Kinetic friction coefficient" />
                </property>
                <property name="steel">
                    <Young_Modulus value="210000000000.0" comment="Young Modulus (N/m2)" />
                    <PoissonRatio value="0.30" comment="Poisson Ratio (-)" />
                    <Restitution_Coefficient value="0.80" comment="Restitution Coefficient (-)" />
                    <Kfric value="0.45" comment="Kinetic friction coefficient" />
                </property>
            </properties>
        </particles>
        <constants>
            <data2d value="false" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.05" units_comment="metres (m)" />
            <h value="0.086602540378" units_comment="metres (m)" />
            <b value="1428571.4286" units_comment="Pascal (Pa)" />
            <massbound value="0.125" units_comment="kg" />
            <massfluid value="0.125" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion />
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="CaseDemolisher_Domain_Actual.vtk" mk="20" mkbound="10" />
            <vtkfile name="CaseDemolisher_Pendulum_Actual.vtk" mk="10-13" mkbound="0-3" />
            <vtkfile name="CaseDemolisher_WreckingBall_Actual.vtk" mk="14" mkbound="4" />
            <vtkfile name="CaseDemolisher_Boxes_Actual.vtk" mk="61-76" mkbound="51-66" />
        </vtkout>
    </execution>
</case>
